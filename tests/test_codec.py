import math

import msgpack
import numpy as np
import pytest

from zenoqi.shared_memory.codec import CodecError, decode, encode, type_name


def test_types_survive_exactly():
    value = {"f": 0.1, "i": 2**40, "s": "é", "b": b"\x00\xff", "l": [1, [2.5, None]], "t": True}
    out = decode(encode(value))
    assert out == value
    assert type(out["f"]) is float and out["f"] == 0.1  # 64-bit, no float32 truncation
    assert isinstance(out["b"], bytes) and isinstance(out["s"], str)


def test_numpy_values_encode_as_plain():
    assert decode(encode({"a": np.float64(1.5), "v": np.arange(3)})) == {"a": 1.5, "v": [0, 1, 2]}


@pytest.mark.parametrize("payload,msg", [
    (b"", "empty"),
    (b"\xc1", "malformed"),
    (msgpack.packb(1) + b"\x01", "trailing"),
    (b"\x92\x01", "malformed"),
    (b"\x91" * 10000 + b"\x01", r"nested deeper than the decoder's limit \(1024 levels\)"),
])
def test_malformed_payloads_name_the_problem(payload, msg):
    with pytest.raises(CodecError, match=msg):
        decode(payload)


def test_oversized_payload_rejected():
    with pytest.raises(CodecError, match="exceeds the limit of 10 bytes"):
        decode(encode("x" * 100), max_bytes=10)


def test_unencodable_value():
    with pytest.raises(CodecError, match="object"):
        encode(object())


@pytest.mark.parametrize("v,name", [(None, "none"), (True, "bool"), (1, "int"), (math.pi, "float"),
                                    ("s", "string"), (b"b", "binary"), ([1], "list"), ({}, "map")])
def test_type_names(v, name):
    assert type_name(v) == name
