"""read_capture and Tracker against `ridx capture` and `ridx capture --aircraft --json`."""

from __future__ import annotations

import io

import pytest

import ridx

# The spoof corpus (tests/data/spoof, made by examples/make_spoof_corpus.rs): one capture per transport and more.
TRANSPORT_CAPTURES = {
    "ble_legacy": "honest_ble_legacy.pcap",
    "ble_extended": "honest_ble_extended.pcap",
    "wifi_beacon": "honest_wifi_beacon.pcap",
    "wifi_nan": "honest_wifi_nan.pcap",
}


def spoof(root, name):
    return root / "tests" / "data" / "spoof" / name


def tracked(frames, **options):
    tracker = ridx.Tracker(**options)
    for frame in frames:
        tracker.receive(frame)
    return tracker


@pytest.mark.parametrize("transport", sorted(TRANSPORT_CAPTURES))
def test_frames_of_every_transport_equal_the_cli(cli, root, transport):
    path = spoof(root, TRANSPORT_CAPTURES[transport])
    want = cli.json_lines("capture", str(path))
    frames = list(ridx.read_capture(path))
    assert frames == want and len(frames) > 0
    assert {f["transport"] for f in frames} == {transport}
    # A file object reads the same; so does a path as str.
    with open(path, "rb") as file:
        assert list(ridx.read_capture(file)) == want
    assert list(ridx.read_capture(io.BytesIO(path.read_bytes()))) == want
    assert list(ridx.read_capture(str(path))) == want


@pytest.mark.parametrize("name", sorted(p for p in TRANSPORT_CAPTURES.values()) + ["cloned_id.pcap", "many_ids_one_transmitter.pcap", "replayed.pcap"])
@pytest.mark.parametrize("policy", ["conservative", "cooperative"])
def test_tracker_aircraft_equal_the_cli(cli, root, name, policy):
    path = spoof(root, name)
    want = cli.json_lines("capture", str(path), "--aircraft", "--json", "--policy", policy)
    tracker = tracked(ridx.read_capture(path), policy=policy)
    assert tracker.aircraft() + [tracker.scene()] == want and len(tracker) == len(want) - 1 > 0
    assert all("verdict" in a["trust"] and "findings" in a["trust"] for a in tracker.aircraft())


def test_host_stack_inputs_track_as_the_frames_do(root):
    """bleak's service data and scapy's vendor element give the aircraft the captured frames give."""
    ble = list(ridx.read_capture(spoof(root, "honest_ble_legacy.pcap")))
    by_service_data, by_adv_data = ridx.Tracker(), ridx.Tracker()
    for f in ble:
        service_data = bytes([0x0D, f["counter"]]) + bytes.fromhex(f["hex"])
        assert by_service_data.receive_ble_service_data(service_data, f["address"], f["time"]) is not None
        adv_data = bytes([len(service_data) + 3, 0x16, 0xFA, 0xFF]) + service_data
        assert by_adv_data.receive_ble_advertising_data(adv_data, f["address"], f["time"]) is not None
    from_frames = tracked(ble).aircraft()
    assert by_service_data.aircraft() == by_adv_data.aircraft() == from_frames

    wifi = list(ridx.read_capture(spoof(root, "honest_wifi_beacon.pcap")))
    by_element = ridx.Tracker()
    for f in wifi:
        body = bytes([0xFA, 0x0B, 0xBC, 0x0D, f["counter"]]) + bytes.fromhex(f["hex"])
        element = bytes([0xDD, len(body)]) + body
        address = bytes(int(x, 16) for x in f["address"].split(":"))
        by_element.receive_wifi_element(element if f["counter"] % 2 else body, address, f["time"])
    assert by_element.aircraft() == tracked(wifi).aircraft()

    tracker = ridx.Tracker()
    assert tracker.receive_ble_service_data(b"\x0e\x00", "00:00:00:00:00:01", 0.0) is None  # another app code
    with pytest.raises(ridx.DecodeError):
        tracker.receive_ble_service_data(b"\x0d\x00\x10", "00:00:00:00:00:01", 0.0)  # a message cut short
    with pytest.raises(ValueError):
        tracker.receive_ble_service_data(b"\x0d", "not an address", 0.0)
    assert tracker.stats()["frames"] == 0


def test_a_file_that_is_no_capture_is_an_error(tmp_path):
    bad = tmp_path / "bad.pcap"
    bad.write_bytes(b"hello, not a capture")
    with pytest.raises(ridx.CaptureError):
        ridx.read_capture(bad)
    with pytest.raises(ridx.CaptureError):
        ridx.read_capture(tmp_path / "missing.pcap")


def test_the_sample_capture_tracks_and_judges_as_the_cli(cli, shared_captures):
    path = shared_captures / "odid_wifi_sample.pcap"
    frames = list(ridx.read_capture(path))
    assert frames == cli.json_lines("capture", str(path))
    tracker = tracked(frames)
    want = cli.json_lines("capture", str(path), "--aircraft", "--json")
    assert tracker.aircraft() + [tracker.scene()] == want and len(want) > 1
    assert any(a.get("position") is not None for a in want[:-1])
    assert all(isinstance(a["trust"]["verdict"], str) for a in tracker.aircraft())


def beacon_capture(path, frames):
    """A pcap (link type 105, 802.11) of beacons carrying the Remote ID vendor IE: (time, address, counter, pack)."""
    import struct

    records = [struct.pack("<IHHiIII", 0xA1B2C3D4, 2, 4, 0, 0, 65535, 105)]
    for time, address, counter, pack in frames:
        body = bytes([0xFA, 0x0B, 0xBC, 0x0D, counter]) + pack
        frame = (bytes([0x80, 0, 0, 0]) + b"\xff" * 6 + address + address + b"\0\0"
                 + b"\0" * 8 + struct.pack("<HH", 100, 0x0420) + b"\0\0" + bytes([0xDD, len(body)]) + body)
        seconds = int(time)
        records.append(struct.pack("<IIII", seconds, round((time - seconds) * 1e6), len(frame), len(frame)) + frame)
    path.write_bytes(b"".join(records))


def test_live_conflicts_equal_the_cli(cli, tmp_path):
    base = ridx.decode("12" + "00" * 24)
    basic = ridx.decode("02" + "12" + "00" * 23)
    frames = []
    for t in range(12):
        for k, (address, serial, east) in enumerate([(b"\x02\0\0\0\0\x0a", "RDXA0001", 0.0), (b"\x02\0\0\0\0\x0b", "RDXB0002", 0.00004)]):
            location = {**base, "status": "airborne", "latitude": 52.0, "longitude": 4.0 + east + t * 0.00001,
                        "altitude_geo": 100.0, "speed_horizontal": 1.0, "direction": 90.0, "timestamp": float(t),
                        "horiz_accuracy": 10, "vert_accuracy": 4}
            pack = ridx.encode_pack([{**basic, "uas_id": serial}, location])
            frames.append((1_700_000_000 + t + k * 0.01, address, t, pack))
    path = tmp_path / "two_close.pcap"
    beacon_capture(path, frames)
    want = cli.json_lines("capture", str(path), "--aircraft", "--conflicts", "--json", "--profile", "remote_id")
    assert any(e["event"] == "conflict" for e in want), want
    tracker = ridx.Tracker(conflicts="remote_id", expire_after=30.0)
    for frame in ridx.read_capture(path):
        tracker.receive(frame)
    assert tracker.events() == want
    assert tracker.events() == []  # taken
    conflicts = tracker.conflicts()
    assert len(conflicts) == 1 and conflicts[0]["distance_m"] < conflicts[0]["radius_m"]
    with pytest.raises(ValueError):
        ridx.Tracker(conflicts="no_such_profile")
