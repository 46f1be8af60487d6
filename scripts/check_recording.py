#!/usr/bin/env python3
"""Checks a mobot recording with the official MCAP reader and the reference JSON Schema validator.

    python3 scripts/check_recording.py FILE.mcap [--expect-topic TOPIC ...]

- reads the file twice with the `mcap` package: streaming (chunk CRCs and the data-section CRC
  validated) and seeking (summary, indexes, statistics), and requires both to see the same
  messages, and the statistics to count them;
- requires the `mobot` metadata record (scenario_name, scenario_toml, seed, mobot_version);
- validates every message against the JSON Schema embedded for its channel (`jsonschema`);
- with --expect-topic, requires at least one message on each topic named.

Prints one summary line per topic and exits 1 at the first problem, naming it.
"""

import json
import sys
from collections import Counter

import jsonschema
from mcap.reader import NonSeekingReader, SeekingReader


def fail(message: str) -> None:
    print(f"check_recording: {message}", file=sys.stderr)
    sys.exit(1)


def main(argv: list[str]) -> None:
    if not argv or argv[0].startswith("-"):
        fail("usage: check_recording.py FILE.mcap [--expect-topic TOPIC ...]")
    path = argv[0]
    expected = []
    rest = argv[1:]
    while rest:
        if rest[0] == "--expect-topic" and len(rest) > 1:
            expected.append(rest[1])
            rest = rest[2:]
        else:
            fail(f"unknown argument {rest[0]!r}")

    validators = {}
    counts: Counter = Counter()
    streamed = []
    with open(path, "rb") as f:
        reader = NonSeekingReader(f, validate_crcs=True)
        for schema, channel, message in reader.iter_messages():
            if schema is None or schema.encoding != "jsonschema":
                fail(f"{channel.topic}: no jsonschema schema")
            if channel.message_encoding != "json":
                fail(f"{channel.topic}: message encoding {channel.message_encoding!r}, not json")
            if schema.id not in validators:
                try:
                    schema_doc = json.loads(schema.data)
                except ValueError as e:
                    fail(f"schema {schema.name}: not JSON: {e}")
                cls = jsonschema.validators.validator_for(schema_doc)
                cls.check_schema(schema_doc)
                validators[schema.id] = cls(schema_doc)
            try:
                value = json.loads(message.data)
            except ValueError as e:
                fail(f"{channel.topic} at {message.log_time} ns: not JSON: {e}")
            errors = sorted(validators[schema.id].iter_errors(value), key=lambda e: list(e.path))
            if errors:
                e = errors[0]
                where = "/".join(str(p) for p in e.path)
                fail(
                    f"{channel.topic} at {message.log_time} ns does not match {schema.name}"
                    f" at `{where}`: {e.message}"
                )
            counts[channel.topic] += 1
            streamed.append((channel.topic, message.log_time, message.data))

    with open(path, "rb") as f:
        reader = SeekingReader(f, validate_crcs=True)
        header = reader.get_header()
        if not header.library.startswith("mobot-sim/"):
            fail(f"header library {header.library!r} is not mobot's")
        meta = [m for m in reader.iter_metadata() if m.name == "mobot"]
        if len(meta) != 1:
            fail(f"expected one `mobot` metadata record, found {len(meta)}")
        for key in ("scenario_name", "scenario_toml", "seed", "mobot_version"):
            if key not in meta[0].metadata:
                fail(f"the mobot metadata has no {key!r}")
        int(meta[0].metadata["seed"])
        summary = reader.get_summary()
        if summary is None or summary.statistics is None:
            fail("no summary statistics")
        if summary.statistics.message_count != len(streamed):
            fail(
                f"statistics count {summary.statistics.message_count} messages,"
                f" the data section holds {len(streamed)}"
            )
        indexed = [
            (channel.topic, message.log_time, message.data)
            for _, channel, message in reader.iter_messages(log_time_order=False)
        ]
        if sorted(indexed) != sorted(streamed):
            fail("the indexed (seeking) read differs from the streamed read")

    for topic in expected:
        if counts[topic] == 0:
            fail(f"no message on {topic}")
    for topic, n in sorted(counts.items()):
        print(f"{topic}: {n} messages ok")
    print(f"check_recording: {path}: {len(streamed)} messages valid, library {header.library!r}")


if __name__ == "__main__":
    main(sys.argv[1:])
