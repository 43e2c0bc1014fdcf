"""decode_many against decode, field by field, on every reference message."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

import ridx

FLOATS = ["latitude", "longitude", "direction", "speed_horizontal", "speed_vertical",
          "altitude_baro", "altitude_geo", "height", "timestamp"]
CODES = ["status", "height_type", "horiz_accuracy", "vert_accuracy", "baro_accuracy", "speed_accuracy", "ts_accuracy"]


@pytest.fixture(scope="module")
def enum_codes(root):
    """name -> code per enumeration, from spec/enums.json (the spec's table, not the code under test)."""
    table = json.loads((root / "spec" / "enums.json").read_text())
    return {field: {name: int(code) for code, name in names.items()} for field, names in table.items()}


def code_of(enum_codes, field, value):
    if isinstance(value, int):
        return value
    table = enum_codes["vert_accuracy" if field == "baro_accuracy" else field]
    return table[value]


def test_every_location_and_basic_id_field_equals_decode(reference_vectors, enum_codes):
    messages = [bytes.fromhex(v["hex"]) for v in reference_vectors if len(v.get("hex", "")) == 50]
    assert len(messages) > 800
    rows = ridx.decode_many(np.frombuffer(b"".join(messages), dtype=np.uint8).reshape(-1, 25))
    assert rows.dtype == ridx.MESSAGE_DTYPE and len(rows) == len(messages)
    seen = {0: 0, 1: 0}
    for data, row in zip(messages, rows):
        assert row["message_type"] == data[0] >> 4 and row["protocol_version"] == data[0] & 15
        try:
            want = ridx.decode(data)
        except ridx.DecodeError:
            assert not row["decoded"]
            continue
        kind = want["message_type"]
        assert bool(row["decoded"]) == (kind in ("location", "basic_id")), kind
        if kind == "location":
            seen[1] += 1
            for field in FLOATS:
                value = float(row[field])
                if want[field] is None:
                    assert math.isnan(value), field
                else:
                    # binary32 fields as the JSON's shortest f32 text; lat/lon binary64.
                    assert value == pytest.approx(want[field], rel=1e-7, abs=1e-7), field
            for field in CODES:
                assert row[field] == code_of(enum_codes, field, want[field]), field
        elif kind == "basic_id":
            seen[0] += 1
            assert row["ua_type"] == code_of(enum_codes, "ua_type", want["ua_type"])
            assert row["id_type"] == code_of(enum_codes, "id_type", want["id_type"])
            assert bytes(row["uas_id"]) == data[2:22].rstrip(b"\0")
        else:
            assert math.isnan(row["latitude"])
    assert seen[0] > 100 and seen[1] > 100


def test_bytes_and_arrays_agree_and_bad_shapes_are_refused():
    data = bytes.fromhex("10" + "00" * 24) * 3
    by_bytes = ridx.decode_many(data)
    by_array = ridx.decode_many(np.frombuffer(data, dtype=np.uint8).reshape(3, 25))
    assert by_bytes.tobytes() == by_array.tobytes()
    assert len(ridx.decode_many(b"")) == 0
    with pytest.raises(ValueError):
        ridx.decode_many(np.zeros((2, 24), dtype=np.uint8))
    with pytest.raises(ValueError):
        ridx.decode_many(b"\0" * 26)


def test_to_pandas_gives_the_columns():
    pd = pytest.importorskip("pandas")
    frame = ridx.to_pandas(ridx.decode_many(bytes.fromhex("10" + "00" * 24) * 2))
    assert isinstance(frame, pd.DataFrame) and len(frame) == 2
    assert list(frame.columns) == list(ridx.MESSAGE_DTYPE.names)
