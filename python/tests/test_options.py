"""Every option of every scenario, given a value of the wrong type, raises ValueError naming the
option; text the command line would reject raises ValueError with its message."""

import numpy as np
import pytest

import lpctl

# Values of the wrong type for each kind (a str is the command line's text: checked below).
WRONG = {
    "number": [[1, 2], True, {"a": 1}, object(), np.array([1.0, 2.0]), 1j],
    "integer": [1.5, True, [1], np.float64(2.0)],
    "number list": [{"a": 1}, True, ["a"], [True], [1, "2"], np.zeros((2, 2)), object()],
    "integer list": [[1.5], 1.5, ["1"], {"a": 1}],
    "text": [5, 1.5, [1], True],
    "text list": [[1, 2], 5, ("a", 2)],
    "flag": [1, 0, 1.0, [True], None.__class__],
}

# Command-line text the parser rejects, per kind.
BAD_TEXT = {"number": "abc", "integer": "1.5", "number list": "1,,2", "integer list": "1,x", "flag": "maybe"}


def all_options():
    for s in lpctl.scenarios():
        for o in lpctl.options(s.name):
            yield s.name, o


CASES = [(s, o) for s, o in all_options()]


def test_every_scenario_has_options():
    assert len(CASES) > 20
    assert {o.kind for _, o in CASES} >= {"number", "integer", "number list", "text", "flag"}


@pytest.mark.parametrize("scenario,option", CASES, ids=["%s:%s" % (s, o.name) for s, o in CASES])
def test_wrong_type_raises_value_error_naming_the_option(scenario, option):
    for value in WRONG[option.kind]:
        with pytest.raises(ValueError) as e:
            lpctl.run(scenario, **{option.keyword: value})
        assert "--" + option.name in str(e.value), (value, str(e.value))


@pytest.mark.parametrize("scenario,option", [(s, o) for s, o in CASES if o.kind in BAD_TEXT],
                         ids=["%s:%s" % (s, o.name) for s, o in CASES if o.kind in BAD_TEXT])
def test_bad_text_raises_the_command_line_message(scenario, option):
    with pytest.raises(ValueError) as e:
        lpctl.run(scenario, **{option.keyword: BAD_TEXT[option.kind]})
    assert "--" + option.name in str(e.value)
    assert str(e.value).startswith("lpctl %s: " % scenario)
