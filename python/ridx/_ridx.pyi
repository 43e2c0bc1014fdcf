"""Types of the compiled extension (ridx._ridx); the package ``ridx`` re-exports it."""

from __future__ import annotations

import os
from typing import Any, BinaryIO, Callable, Dict, Iterator, List, Optional, Sequence, Tuple, Union

__version__: str

BytesLike = Union[bytes, bytearray, memoryview]
# A decoded message or pack, as `ridx decode` prints it (JSON: dicts, lists, str, int, float, bool, None).
Json = Dict[str, Any]
# One aircraft's messages for `unmac`: a pack's bytes or hex, a message dict, or a list of messages.
AircraftMessages = Union[str, BytesLike, Json, Sequence[Union[str, BytesLike, Json]]]

class Error(ValueError):
    """Every error ridx raises for bad input."""

class DecodeError(Error):
    """Bytes that are not a valid message or pack. The attributes are the
    CLI error object's keys; None where the error has none."""

    kind: str
    field: Optional[str]
    value: Optional[float]
    min: Optional[float]
    max: Optional[float]
    unknown: Optional[float]
    index: Optional[int]
    message: str

class EncodeError(Error):
    """A message that cannot be encoded: which field, its value, its range."""

    kind: str
    field: Optional[str]
    value: Optional[float]
    min: Optional[float]
    max: Optional[float]
    unknown: Optional[float]
    index: Optional[int]
    message: str

class CaptureError(Error):
    """A capture that cannot be read."""

class EvaluationError(Error):
    """Inputs the uNMAC evaluator or the study refuse."""

def decode(data: Union[BytesLike, str], *, strict: bool = False) -> Json:
    """One message or pack (bytes or hex) as the dict `ridx decode` prints.

    >>> ridx.decode("0212534e31" + "00" * 20)["uas_id"]
    'SN1'
    """

def encode(message: Json, *, strict: bool = False) -> bytes:
    """A message or pack dict (as `decode` returns) to its bytes: `ridx encode`."""

def encode_pack(messages: Sequence[Json], *, protocol_version: Optional[int] = None, strict: bool = False) -> bytes:
    """Message dicts as one message pack's bytes."""

def sizes(intervals: Sequence[float] = ...) -> Json:
    """Bytes, frames and air time per transport and format: `ridx sizes --json`."""

_RECORD_FIELDS: List[Tuple[str, str, int]]
_RECORD_SIZE: int

def _decode_many(data: bytes) -> bytearray: ...
def _decode_many_into(data: bytes, out: bytearray) -> None: ...

class Capture(Iterator[Json]):
    """The Remote ID frames of a capture, as the lines of `ridx capture`."""

    def __iter__(self) -> Capture: ...
    def __next__(self) -> Json: ...
    @property
    def stats(self) -> Dict[str, Any]:
        """packets, remote_id, bad_crc, no_remote_id, malformed, record_errors, unknown_link_types."""
    @property
    def errors(self) -> List[str]:
        """The first records refused (skipped); `stats` counts them all."""
    @property
    def format(self) -> str:
        """"pcap" or "pcapng"."""

def read_capture(source: Union[str, os.PathLike, BinaryIO]) -> Capture:
    """Iterates a pcap / pcapng capture's Remote ID frames, lazily.

    >>> for frame in ridx.read_capture("flight.pcap"):
    ...     print(frame["transport"], frame["message"]["message_type"])
    """

Address = Union[str, BytesLike]

class Tracker:
    """Frames in, aircraft (with trust verdicts and findings) out: `ridx capture --aircraft --json`."""

    def __init__(
        self,
        *,
        policy: str = "conservative",
        trusted_keys: Optional[Union[str, os.PathLike]] = None,
        conflicts: Optional[str] = None,
        expire_after: Optional[float] = None,
    ) -> None: ...
    def receive(self, frame: Json) -> Optional[int]:
        """A frame dict of `read_capture`; the aircraft number, or None when not used."""
    def receive_ble_advertising_data(self, adv_data: BytesLike, address: Address, time: float) -> Optional[int]:
        """BLE AD structures from an advertising report."""
    def receive_ble_service_data(self, service_data: BytesLike, address: Address, time: float) -> Optional[int]:
        """The service data of UUID 0xFFFA (bleak's `service_data[...]`)."""
    def receive_wifi_element(self, element: BytesLike, address: Address, time: float) -> Optional[int]:
        """An 802.11 vendor-specific element, whole or its body (scapy's Dot11Elt ID 221)."""
    def advance(self, now: float) -> None:
        """Moves the capture clock without a frame, expiring aircraft not heard for `expire_after`."""
    def events(self) -> List[Json]:
        """Live events since the last call: appeared, changed, verdict, expired, conflict, cleared."""
    def conflicts(self) -> List[Json]:
        """The pairs in conflict now, with their latest alert."""
    def scene(self) -> Json:
        """The scene's judgement (the last line of `ridx capture --aircraft --json`)."""
    def aircraft(self) -> List[Json]:
        """One summary per aircraft, with `trust` (verdict, reasons, findings, overrides)."""
    def stats(self) -> Dict[str, int]: ...
    def __len__(self) -> int: ...

def unmac(
    a: AircraftMessages,
    b: AircraftMessages,
    *,
    profile: Optional[str] = None,
    policy: Optional[str] = None,
    interval: Optional[float] = None,
    trusted_keys: Optional[Union[str, os.PathLike]] = None,
) -> Json:
    """The uNMAC radius per profile with its terms: `ridx unmac A B --json [--policy P]`."""

def study_config(
    *,
    trajectories: Optional[int] = None,
    densities: Sequence[float] = ...,
    intervals: Sequence[float] = ...,
    error: str = "realised",
    takeoff: str = "sync",
    seed: int = 1,
    paper: bool = False,
    quantise: bool = True,
) -> Json:
    """The `config` object of `ridx simulate --json` for these options."""

def simulate(
    *,
    trajectories: Optional[int] = None,
    densities: Sequence[float] = ...,
    intervals: Sequence[float] = ...,
    error: str = "realised",
    takeoff: str = "sync",
    seed: int = 1,
    paper: bool = False,
    quantise: bool = True,
    threads: Optional[int] = None,
    progress: Optional[Callable[[int, int], Any]] = None,
) -> List[Json]:
    """The flight study's `results` (`ridx simulate --json`), the GIL released while it runs."""
