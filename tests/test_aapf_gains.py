"""Gains and x_form validation: bad values are refused with the name and the value."""

import dataclasses
import math
import re

import pytest

from aapf_pid import X_FORMS, Gains, NonlinearPID, check_x_form, potential, velocity_field

GAIN_NAMES = (
    "alpha", "beta", "gamma", "epsilon",
    "delta_ix1", "delta_ix2", "delta_iy", "delta_iz",
    "delta_dx1", "delta_dx2", "delta_dy", "delta_dz",
)  # fmt: skip


def test_field_names_are_the_yaml_keys_in_order():
    assert Gains.field_names() == GAIN_NAMES
    assert tuple(f.name for f in dataclasses.fields(Gains)) == GAIN_NAMES


def test_defaults_are_the_papers_p_controller():
    g = Gains()
    # Figure 9's constants with Table 2 row P (1b); every delta 0 = plain AAPF
    assert (g.alpha, g.beta, g.gamma, g.epsilon) == (10.0, 10.0, 1.0, 0.3)
    assert all(getattr(g, name) == 0.0 for name in GAIN_NAMES if name.startswith("delta"))


def test_brief_example_constructs():
    g = Gains(alpha=10.0, beta=10.0, gamma=1.0, epsilon=0.3,
              delta_ix1=0.0, delta_ix2=0.0, delta_iy=1.0, delta_iz=1.0,
              delta_dx1=0.0, delta_dx2=0.0, delta_dy=10.0, delta_dz=10.0)  # fmt: skip
    assert g.delta_dy == 10.0
    assert g.as_dict()["delta_iy"] == 1.0


def test_keyword_only_and_frozen():
    with pytest.raises(TypeError):
        Gains(10.0)  # type: ignore[misc]
    g = Gains()
    with pytest.raises(dataclasses.FrozenInstanceError):
        g.alpha = 1.0  # type: ignore[misc]


def test_ints_are_stored_as_floats():
    g = Gains(alpha=2, delta_iy=1)
    assert type(g.alpha) is float and type(g.delta_iy) is float


@pytest.mark.parametrize("name", GAIN_NAMES)
@pytest.mark.parametrize("bad", [-1.0, -1e-300, math.inf, -math.inf, math.nan])
def test_negative_or_non_finite_gain_is_refused_with_name_and_value(name, bad):
    with pytest.raises(ValueError) as info:
        Gains(**{name: bad})
    message = str(info.value)
    assert f"Gains.{name}" in message
    assert repr(bad) in message


def test_message_format_matches_the_brief():
    with pytest.raises(ValueError, match=r"^Gains\.gamma must be finite and >= 0, got -1\.0$"):
        Gains(gamma=-1.0)


@pytest.mark.parametrize("bad", ["1.0", None, True, [1.0]])
def test_non_numeric_gain_is_refused(bad):
    with pytest.raises(ValueError, match="Gains.beta"):
        Gains(beta=bad)


def test_zero_gains_are_allowed():
    g = Gains(alpha=0.0, beta=0.0, gamma=0.0, epsilon=0.0)
    assert g.alpha == 0.0


def test_from_mapping_refuses_unknown_keys_by_name():
    assert Gains.from_mapping({"alpha": 1.0}).alpha == 1.0
    with pytest.raises(ValueError, match="'delta_ix3'"):
        Gains.from_mapping({"delta_ix3": 1.0})


def test_x_forms():
    assert X_FORMS == ("printed", "normalized")
    for form in X_FORMS:
        assert check_x_form(form) == form
        NonlinearPID(Gains(), x_form=form)


@pytest.mark.parametrize("bad", ["Printed", "normalised", "", None, 1])
def test_bad_x_form_is_refused_with_its_value(bad):
    with pytest.raises(ValueError, match=rf"x_form.*{re.escape(repr(bad))}$"):
        NonlinearPID(Gains(), x_form=bad)
    with pytest.raises(ValueError, match="x_form"):
        potential(0.0, 0.0, 0.0, Gains(), 15.0, bad)
    with pytest.raises(ValueError, match="x_form"):
        velocity_field(0.0, 0.0, 0.0, Gains(), 15.0, bad)


def test_controller_needs_gains_object():
    with pytest.raises(TypeError, match="Gains"):
        NonlinearPID({"alpha": 1.0})  # type: ignore[arg-type]
