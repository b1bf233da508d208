"""Docstrings on every public function, class, method and property; help(lpctl.run) lists the
scenarios' options."""

import pydoc

import lpctl
from lpctl import lp


def undocumented(cls):
    missing = []
    for name, member in vars(cls).items():
        if name.startswith("_") and name != "__init__":
            continue
        if not (callable(member) or isinstance(member, property)):
            continue
        lines = [line for line in (member.__doc__ or "").strip().splitlines() if line.strip()]
        # pybind11 starts a doc with the signature line: the text must say more.
        text = [line for line in lines if not line.startswith((name + "(", "__init__(", "Overloaded"))]
        if not text:
            missing.append("%s.%s" % (cls.__name__, name))
    return missing


def test_every_public_name_has_a_docstring():
    missing = []
    for cls in (lpctl.HorizonLp, lpctl.TrackingLp, lp.Model, lp.Solver, lpctl.Run, lpctl.Interrupted, lpctl.RunFailed):
        assert (cls.__doc__ or "").strip(), cls
        missing += undocumented(cls)
    for module in (lpctl, lp):
        assert module.__doc__.strip()
        for name in module.__all__:
            if not (getattr(module, name).__doc__ or "").strip():
                missing.append(name)
    assert missing == []


def test_help_of_run_lists_the_options():
    text = pydoc.render_doc(lpctl.run, renderer=pydoc.plaintext)
    for s in lpctl.scenarios():
        assert s.name + ":" in text
    for o in lpctl.options("mass-offset"):
        assert o.keyword + "=" in text
