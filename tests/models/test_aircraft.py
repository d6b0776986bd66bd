"""The aircraft type list a config is checked against is OpenAP's own."""

from openap import prop

from models.air.flight.aircraft import available_types


def test_type_list_equals_openap():
    types = available_types()
    assert types == tuple(sorted(prop.available_aircraft(use_synonym=False)))
    assert "a320" in types and len(types) > 20
