"""Validate a shipsim MCAP file with the official Python reader (pip package `mcap`).

Usage: python3 check_mcap.py FILE.mcap EXPECTED_SAMPLES [EXPECTED_STATUS]
EXPECTED_SAMPLES may be `any` (an interrupted run: any count, equal on the three channels and
equal to the `samples` of the `shipsim_status` record). EXPECTED_STATUS (`complete` or
`interrupted`) is checked against the `shipsim_status` metadata record when given.
Prints one JSON line with what it found; exits non-zero on any failed check.
"""
import json
import sys

from mcap.reader import make_reader

path = sys.argv[1]
expected = None if sys.argv[2] == "any" else int(sys.argv[2])
expected_status = sys.argv[3] if len(sys.argv) > 3 else None
with open(path, "rb") as f:
    reader = make_reader(f)
    summary = reader.get_summary()
    assert summary is not None, "summary section missing"
    topics = sorted(c.topic for c in summary.channels.values())
    for c in summary.channels.values():
        schema = summary.schemas[c.schema_id]
        assert schema.encoding == "jsonschema", schema.encoding
        json.loads(schema.data)
        assert c.message_encoding == "json"
    counts = {}
    last = {}
    for schema, channel, message in reader.iter_messages(log_time_order=False):
        t = channel.topic
        counts[t] = counts.get(t, 0) + 1
        assert message.log_time >= last.get(t, 0), "log_time not monotonic on " + t
        last[t] = message.log_time
        json.loads(message.data)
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
for t in ["/heave", "/pitch", "/wetted_volume"]:
    assert t in topics, "missing channel " + t
    assert counts.get(t) == expected, (t, counts.get(t), expected)
assert int(status["samples"]) == expected, (status, expected)
if expected_status is not None:
    assert status["status"] == expected_status, (status, expected_status)
assert len(attachments) == 1, attachments
print(json.dumps({"topics": topics, "counts": counts, "metadata": metadata["shipsim"],
                  "status": status,
                  "attachments": attachments}))
