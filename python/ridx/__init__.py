"""ridx: Remote ID (ASTM F3411-22a / ASD-STAN EN 4709-002), exact.

The compiled extension ``ridx._ridx`` does the work; this package re-exports
it, and gives ``decode_many`` its numpy dtype and ``to_pandas`` its frame.

>>> import ridx
>>> m = ridx.decode(bytes.fromhex("02" + "12" + "534e31".ljust(46, "0")))
>>> m["message_type"], m["uas_id"]
('basic_id', 'SN1')
>>> ridx.encode(m) == bytes.fromhex("02" + "12" + "534e31".ljust(46, "0"))
True
"""

from __future__ import annotations

from typing import Any

from . import _ridx
from ._ridx import (
    Capture,
    CaptureError,
    DecodeError,
    EncodeError,
    Error,
    EvaluationError,
    Tracker,
    decode,
    encode,
    encode_pack,
    read_capture,
    simulate,
    sizes,
    study_config,
    unmac,
)

__version__: str = _ridx.__version__

__all__ = [
    "Capture",
    "CaptureError",
    "DecodeError",
    "EncodeError",
    "Error",
    "EvaluationError",
    "MESSAGE_DTYPE",
    "Tracker",
    "decode",
    "decode_many",
    "encode",
    "encode_pack",
    "read_capture",
    "simulate",
    "sizes",
    "study_config",
    "to_pandas",
    "unmac",
]


def _message_dtype() -> Any:
    import numpy as np

    names, formats, offsets = zip(*_ridx._RECORD_FIELDS)
    return np.dtype(
        {"names": list(names), "formats": list(formats), "offsets": list(offsets), "itemsize": _ridx._RECORD_SIZE}
    )


try:
    MESSAGE_DTYPE = _message_dtype()
except ImportError:  # numpy missing: decode_many says so when called
    MESSAGE_DTYPE = None


def decode_many(messages: Any, out: Any = None) -> Any:
    """Decodes n messages of 25 bytes into a numpy structured array of
    ``MESSAGE_DTYPE``, one record per message, with no Python object per
    message and the GIL released while it runs.

    ``messages``: a uint8 array of shape (n, 25), or bytes of n × 25 bytes.
    Location rows fill ``latitude`` … ``ts_accuracy`` (an unknown value, the
    JSON's null, is NaN); Basic ID rows fill ``ua_type``, ``id_type`` and
    ``uas_id``; every row has ``message_type``, ``protocol_version`` and
    ``decoded`` (False for a row of another type or that did not decode).
    Enum columns hold the wire codes.

    ``out``: an earlier result of the same length to write into instead of a
    new array (a receiver's loop reuses one; a new array's memory is mapped
    page by page as it is first written, which costs more than the decoding).

    >>> import numpy as np, ridx
    >>> rows = ridx.decode_many(np.zeros((2, 25), dtype=np.uint8))  # two Basic IDs of zeros
    >>> rows["message_type"].tolist(), rows["decoded"].tolist()
    ([0, 0], [True, True])
    >>> ridx.decode_many(np.zeros((2, 25), dtype=np.uint8), out=rows) is rows
    True
    """
    import numpy as np

    if isinstance(messages, (bytes, bytearray, memoryview)):
        data = bytes(messages)
    else:
        array = np.ascontiguousarray(messages, dtype=np.uint8)
        if array.ndim != 2 or array.shape[1] != 25:
            raise ValueError(f"expected an array of shape (n, 25), got {array.shape}")
        data = array.tobytes()
    if out is None:
        return np.frombuffer(_ridx._decode_many(data), dtype=MESSAGE_DTYPE)
    buffer = getattr(getattr(out, "base", None), "obj", None)
    if not isinstance(buffer, bytearray) or getattr(out, "dtype", None) != MESSAGE_DTYPE:
        raise ValueError("out must be an array decode_many returned (its records, whole)")
    _ridx._decode_many_into(data, buffer)
    return out


def to_pandas(rows: Any) -> Any:
    """A pandas DataFrame of ``decode_many``'s records, or of a list of dicts
    (``simulate``, ``Tracker.aircraft``; nested dicts become dotted columns).
    Needs pandas (``pip install pandas``)."""
    try:
        import pandas as pd
    except ImportError as e:  # pragma: no cover - depends on the environment
        raise ImportError("to_pandas needs pandas: pip install pandas") from e
    if isinstance(rows, list):
        return pd.json_normalize(rows)
    return pd.DataFrame.from_records(rows)
