"""decode / encode / sizes against the CLI's JSON, on every reference vector."""

from __future__ import annotations

import json

import pytest

import ridx


def vector_hexes(vectors: list) -> list[str]:
    return [v["hex"] for v in vectors if "hex" in v]


@pytest.mark.parametrize("strict", [False, True])
def test_every_reference_vector_decodes_to_the_cli_json(cli, reference_vectors, strict):
    hexes = vector_hexes(reference_vectors)
    assert len(hexes) > 1200
    args = ["decode", "--strict"] if strict else ["decode"]
    expected = cli.json_lines(*args, stdin="\n".join(hexes) + "\n")
    assert len(expected) == len(hexes)
    for hex_text, want in zip(hexes, expected):
        data = bytes.fromhex(hex_text)
        if "error" in want:
            with pytest.raises(ridx.DecodeError) as caught:
                ridx.decode(data, strict=strict)
            for key, value in want["error"].items():
                assert getattr(caught.value, key) == value, (hex_text, key)
        else:
            # Every input form gives the same dict.
            assert ridx.decode(data, strict=strict) == want, hex_text
            assert ridx.decode(bytearray(data), strict=strict) == want
            assert ridx.decode(memoryview(data), strict=strict) == want
            assert ridx.decode(hex_text, strict=strict) == want


def test_every_reference_vector_encodes_as_the_cli_does(cli, reference_vectors):
    hexes = vector_hexes(reference_vectors)
    decoded = [line for line in cli.json_lines("decode", stdin="\n".join(hexes) + "\n") if "error" not in line]
    expected = cli.run("encode", stdin="\n".join(json.dumps(d) for d in decoded) + "\n").stdout.splitlines()
    assert len(expected) == len(decoded) > 1000
    for message, want in zip(decoded, expected):
        if want.startswith("{"):
            error = json.loads(want)["error"]
            with pytest.raises(ridx.EncodeError) as caught:
                ridx.encode(message)
            assert caught.value.field == error.get("field")
        else:
            assert ridx.encode(message).hex() == want


def test_a_pack_is_built_from_its_messages(cli, reference_vectors):
    pack_hex = next(v["hex"] for v in reference_vectors if v.get("name") == "MessagePack" and v["kind"] == "roundtrip")
    pack = ridx.decode(pack_hex)
    assert pack["message_type"] == "message_pack"
    rebuilt = ridx.encode_pack(pack["messages"], protocol_version=pack["protocol_version"])
    assert rebuilt == ridx.encode(pack) == bytes.fromhex(cli.run("encode", json.dumps(pack)).stdout.strip())


def test_decode_errors_carry_the_field_value_and_range(cli):
    for bad in ["0212", "f0190a" + "00" * 250, "0x02 0x12 zz", "f0180100" + "00" * 25, "10" + "00" * 25]:
        want = cli.json_lines("decode", bad)[0]["error"]
        with pytest.raises(ridx.DecodeError) as caught:
            ridx.decode(bad)
        error = caught.value
        assert isinstance(error, ridx.Error) and isinstance(error, ValueError)
        assert str(error) == want["message"]
        for key in ["kind", "field", "value", "min", "max", "unknown", "index"]:
            assert getattr(error, key) == want.get(key), key
    with pytest.raises(TypeError):
        ridx.decode(25)


def test_encode_errors_carry_the_field_value_and_range(cli):
    location = ridx.decode("10" + "00" * 24)
    for field, value in [("direction", 400.0), ("latitude", 91.0), ("altitude_geo", 40000.0), ("status", "flying")]:
        bad = {**location, field: value}
        want = cli.json_lines("encode", json.dumps(bad))[0]["error"]
        with pytest.raises(ridx.EncodeError) as caught:
            ridx.encode(bad)
        assert str(caught.value) == want["message"]
        assert caught.value.field == field
        for key in ["kind", "field", "value", "min", "max", "unknown", "index"]:
            assert getattr(caught.value, key) == want.get(key), key
    with pytest.raises(ridx.EncodeError):
        ridx.encode({"message_type": "basic_id"})
    with pytest.raises(TypeError):
        ridx.encode({"message_type": "location", "direction": float("nan")})


EXTENSION = {
    "message_type": "unmac_extension", "carriage": "self_id", "version": 1, "candidate": 2,
    "airframe_kind": "actual", "airframe_size_m": 0.92, "horizontal_error_m": 1.9, "vertical_error_m": None,
    "interval_s": 0.1, "location_timestamp": 6123, "uas_id_check": 4660, "reserved_flag": False,
    "reserved": [0, 0, 0, 0, 0, 0, 0, 0],
}


@pytest.mark.parametrize("carriage", ["self_id", "native"])
def test_the_extension_encodes_and_decodes_as_the_cli(cli, carriage):
    extension = {**EXTENSION, "carriage": carriage}
    want = cli.run("encode", json.dumps(extension)).stdout.strip()
    data = ridx.encode(extension)
    assert data.hex() == want
    decoded = ridx.decode(data)
    assert decoded == cli.json_lines("decode", want)[0]
    assert decoded["message_type"] == "unmac_extension" and decoded["carriage"] == carriage
    with pytest.raises(ridx.EncodeError) as caught:
        ridx.encode({**extension, "interval_s": -1.0})
    want_error = cli.json_lines("encode", json.dumps({**extension, "interval_s": -1.0}))[0]["error"]
    assert str(caught.value) == want_error["message"]
    assert caught.value.field == want_error.get("field")


@pytest.mark.parametrize("intervals", [[1.0, 0.1, 0.02], [0.5]])
def test_sizes_equal_the_cli(cli, intervals):
    args = ["sizes", "--json"] + [arg for dt in intervals for arg in ("--interval", str(dt))]
    assert ridx.sizes(intervals) == cli.json_lines(*args)[0]
    with pytest.raises(ridx.EvaluationError):
        ridx.sizes([0.0])
