"""The ``--json`` schemas of docs/schemas/ loaded for the tests: ``validate(verb, document)``."""

import json
from pathlib import Path

from jsonschema import Draft202012Validator
from referencing import Registry, Resource

SCHEMAS = Path(__file__).resolve().parents[1] / "docs" / "schemas"
DOCUMENTS = {p.name.removesuffix(".schema.json"): json.loads(p.read_text()) for p in SCHEMAS.glob("*.schema.json")}
REGISTRY = Registry().with_resources([(s["$id"], Resource.from_contents(s)) for s in DOCUMENTS.values()])


def validator(verb):
    """A draft 2020-12 validator of ``verb``'s schema (shared definitions resolved)."""
    return Draft202012Validator(DOCUMENTS[verb], registry=REGISTRY)


def validate(verb, document):
    """``document`` when it is valid against ``verb``'s schema; fails naming the first errors."""
    errors = [f"{list(e.absolute_path)}: {e.message}" for e in validator(verb).iter_errors(document)]
    assert not errors, errors[:3]
    return document
