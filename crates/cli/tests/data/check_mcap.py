"""Validate a shipsim MCAP file with the official Python reader (pip package `mcap`).

Usage: python3 check_mcap.py FILE.mcap EXPECTED_SAMPLES [EXPECTED_STATUS]
EXPECTED_SAMPLES may be `any` (an interrupted run: any count, equal on every channel and equal
to the `samples` of the `shipsim_status` record). EXPECTED_STATUS (`complete` or `interrupted`)
is checked against the `shipsim_status` metadata record when given.
Messages are `ros1` with `ros1msg` schemas of `float64` fields: each message is decoded (its
fields' little-endian doubles) and checked finite, and the scalar channels against `/state`.
Chunk and data-section CRCs are validated. When the ROS 1 decoder `mcap_ros1` (pip package
`mcap-ros1-support`) is importable, every message is decoded through it too and must give the same
values. Prints one JSON line with what it found; exits
non-zero on any failed check.
"""
import json
import math
import struct
import sys

from mcap.reader import make_reader
from mcap.stream_reader import StreamReader


def float64_fields(text):
    """Field names of a schema made of `float64 NAME` lines (comments after `#`)."""
    names = []
    for line in text.splitlines():
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        words = line.split()
        assert len(words) == 2 and words[0] == "float64", "not a float64 field: " + line
        names.append(words[1])
    return names


try:
    from mcap_ros1.decoder import DecoderFactory
except ImportError:
    DecoderFactory = None

path = sys.argv[1]
expected = None if sys.argv[2] == "any" else int(sys.argv[2])
expected_status = sys.argv[3] if len(sys.argv) > 3 else None
# Data-section CRC (and every record's framing) through the non-seeking reader.
with open(path, "rb") as f:
    records = sum(1 for _ in StreamReader(f, validate_crcs=True).records)
with open(path, "rb") as f:
    reader = make_reader(f, validate_crcs=True)
    summary = reader.get_summary()
    assert summary is not None, "summary section missing"
    topics = sorted(c.topic for c in summary.channels.values())
    fields = {}
    for c in summary.channels.values():
        schema = summary.schemas[c.schema_id]
        assert schema.encoding == "ros1msg", schema.encoding
        assert c.message_encoding == "ros1", c.message_encoding
        fields[c.topic] = float64_fields(schema.data.decode())
    assert summary.statistics is not None, "statistics missing"
    assert len(summary.chunk_indexes) == summary.statistics.chunk_count
    counts = {}
    last = {}
    state = {}
    scalars = {}
    for schema, channel, message in reader.iter_messages(log_time_order=False):
        t = channel.topic
        counts[t] = counts.get(t, 0) + 1
        assert message.log_time >= last.get(t, 0), "log_time not monotonic on " + t
        last[t] = message.log_time
        names = fields[t]
        assert len(message.data) == 8 * len(names), (t, len(message.data))
        values = struct.unpack("<%dd" % len(names), message.data)
        assert all(math.isfinite(v) for v in values), (t, values)
        decoded = dict(zip(names, values))
        if t == "/state":
            state[message.sequence] = decoded
        elif t in ("/heave", "/pitch", "/wetted_volume"):
            scalars[(t, message.sequence)] = decoded
    for (t, seq), decoded in scalars.items():
        name = t[1:]
        assert decoded[name] == state[seq][name], (t, seq, decoded, state[seq])
    assert summary.statistics.message_count == sum(counts.values())
    ros1_decoded = 0
    if DecoderFactory is not None:
        f.seek(0)
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        for schema, channel, message, decoded in reader.iter_decoded_messages():
            names = fields[channel.topic]
            values = struct.unpack("<%dd" % len(names), message.data)
            assert tuple(getattr(decoded, n) for n in names) == values, (channel.topic, decoded)
            ros1_decoded += 1
        assert ros1_decoded == sum(counts.values())
    f.seek(0)
    reader = make_reader(f)
    metadata = {m.name: dict(m.metadata) for m in reader.iter_metadata()}
    f.seek(0)
    reader = make_reader(f)
    attachments = [a.name for a in reader.iter_attachments()]
assert "shipsim" in metadata, metadata
assert "shipsim_status" in metadata, metadata
status = metadata["shipsim_status"]
if expected is None:
    expected = int(status["samples"])
for t in ["/heave", "/pitch", "/wetted_volume", "/state"]:
    assert t in topics, "missing channel " + t
for t in topics:
    assert counts.get(t, 0) == expected, (t, counts.get(t, 0), expected)
assert int(status["samples"]) == expected, (status, expected)
if expected_status is not None:
    assert status["status"] == expected_status, (status, expected_status)
assert len(attachments) == 1, attachments
print(json.dumps({"topics": topics, "counts": counts, "fields": fields, "records": records,
                  "ros1_decoded": ros1_decoded,
                  "metadata": metadata["shipsim"], "status": status,
                  "attachments": attachments}))
