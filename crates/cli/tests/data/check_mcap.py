"""Validate a shipsim MCAP file with the official Python reader (pip package `mcap`).

Usage: python3 check_mcap.py FILE.mcap EXPECTED_SAMPLES
Prints one JSON line with what it found; exits non-zero on any failed check.
"""
import json
import sys

from mcap.reader import make_reader

path, expected = sys.argv[1], int(sys.argv[2])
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
for t in ["/heave", "/pitch", "/wetted_volume"]:
    assert t in topics, "missing channel " + t
    assert counts.get(t) == expected, (t, counts.get(t), expected)
assert "shipsim" in metadata, metadata
assert len(attachments) == 1, attachments
print(json.dumps({"topics": topics, "counts": counts, "metadata": metadata["shipsim"],
                  "attachments": attachments}))
