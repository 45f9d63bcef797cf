"""Validates documents against the OGC API - Processes 1.0 schemas in ogc-schemas/ (YAML, OpenAPI 3.0
flavour of JSON Schema: draft 4 semantics such as a boolean exclusiveMinimum)."""
import os
import re
import urllib.parse

import jsonschema
import yaml

SCHEMA_DIR = os.path.join(os.path.dirname(os.path.abspath(__file__)), "ogc-schemas")
RFC3339 = re.compile(r"^\d{4}-\d{2}-\d{2}T\d{2}:\d{2}:\d{2}(\.\d+)?(Z|[+-]\d{2}:\d{2})$")


def _load(uri):
    path = urllib.parse.urlparse(uri).path
    with open(path) as stream:
        return yaml.safe_load(stream)


def validate(document, schema_file):
    """Raises jsonschema.ValidationError when `document` does not match `schema_file`."""
    uri = "file://" + os.path.join(SCHEMA_DIR, schema_file)
    schema = _load(uri)
    resolver = jsonschema.RefResolver(uri, schema, handlers={"file": _load})
    jsonschema.Draft4Validator(schema, resolver=resolver).validate(document)
    _check_times(document)


def _check_times(document):
    """The schemas say format: date-time; the validator does not check formats without extras."""
    if isinstance(document, dict):
        for key, value in document.items():
            if key in ("created", "started", "finished", "updated") and value is not None:
                if not RFC3339.match(value):
                    raise jsonschema.ValidationError("%s is not RFC 3339: %r" % (key, value))
            _check_times(value)
    elif isinstance(document, list):
        for item in document:
            _check_times(item)
