"""Validates JSON files (scenes, sweep files) against a JSON Schema; one line per failure."""
import json
import sys

import jsonschema

schema = json.load(open(sys.argv[1]))
jsonschema.Draft202012Validator.check_schema(schema)
validator = jsonschema.Draft202012Validator(schema)
bad = 0
for path in sys.argv[2:]:
    for error in validator.iter_errors(json.load(open(path))):
        print(f"{path}: {'/'.join(map(str, error.path))}: {error.message}")
        bad += 1
print(f"{len(sys.argv) - 2} files, {bad} errors")
sys.exit(1 if bad else 0)
