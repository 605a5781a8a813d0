#!/usr/bin/env python3
"""Checks JSON files against a JSON Schema (docs/schema/) with the jsonschema package.

    tools/check-json-schema.py SCHEMA.json FILE...

Prints one line per file, "ok FILE" or "invalid FILE: the first error", and exits 0 (3 when a
file is not JSON). Without the jsonschema package (Debian: python3-jsonschema) it prints
"SKIPPED: ..." and exits 0, so that a test can say why it did not run.
"""
import json
import sys

try:
    import jsonschema
except ImportError:
    print("SKIPPED: the Python package jsonschema is missing (Debian: apt-get install python3-jsonschema)")
    sys.exit(0)


def main():
    if len(sys.argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    with open(sys.argv[1]) as f:
        schema = json.load(f)
    validator_class = jsonschema.validators.validator_for(schema)
    validator_class.check_schema(schema)
    validator = validator_class(schema)
    status = 0
    for path in sys.argv[2:]:
        try:
            with open(path) as f:
                document = json.load(f)
        except (OSError, ValueError, RecursionError) as e:
            print(f"unreadable {path}: {e}")
            status = 3
            continue
        error = jsonschema.exceptions.best_match(validator.iter_errors(document))
        if error is None:
            print(f"ok {path}")
        else:
            where = "/".join(str(p) for p in error.absolute_path)
            print(f"invalid {path}: {where}: {error.message}"[:300].replace("\n", " "))
    return status


if __name__ == "__main__":
    sys.exit(main())
