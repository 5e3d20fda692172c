"""The registries' one shape (harness/core/registry.py), through the controller, wind and metric
registries: the refusals word for word, a refused spec left out, a block's spec gone after it."""

from __future__ import annotations

from typing import Literal

import pytest
from pydantic import BaseModel

from harness.controllers import ControllerSpec, controller_spec, controller_types, register_controller
from harness.controllers.aapf_pid import AapfPidConfig
from harness.core.base import FieldError
from harness.metrics.extra import MetricSpec, metric_names, registered_metric
from harness.metrics.extra.registry import register_metric
from harness.metrics.names import Figure
from harness.wind.registry import (
    WindConfig,
    WindSpec,
    parse_wind,
    register_wind,
    registered_wind,
    wind_spec,
    wind_types,
)


class _Untagged(BaseModel):
    speed_mps: float = 0.0


class _Calm(WindConfig):
    type: Literal["toy_calm"] = "toy_calm"


CALM = WindSpec(type="toy_calm", config=_Calm, build=lambda config, course_at_s: None)  # type: ignore[arg-type,return-value]


def _metric(name: str, key: str = "toy_key_m") -> MetricSpec:
    return MetricSpec(name=name, figures=(Figure(key, "m", "toy"),), columns=("time_s",), compute=lambda c: {key: 0.0})


@pytest.mark.parametrize("register, spec, message", [
    (register_controller, ControllerSpec(type="a b", config=AapfPidConfig, build=lambda c, lim: None),  # type: ignore[arg-type,return-value]
     "controller type must be an identifier, got 'a b'"),
    (register_wind, WindSpec(type="", config=_Calm, build=lambda c, course: None),  # type: ignore[arg-type,return-value]
     "wind type must be an identifier, got ''"),
    (register_metric, _metric("x-y"), "metric name must be an identifier, got 'x-y'"),
    (register_wind, WindSpec(type="steady", config=_Calm, build=lambda c, course: None),  # type: ignore[arg-type,return-value]
     "wind type 'steady' is registered already"),
    (register_wind, WindSpec(type="toy_untagged", config=_Untagged, build=lambda c, course: None),  # type: ignore[arg-type,return-value]
     "_Untagged has no 'type' field"),
])
def test_a_refused_spec_is_named_and_not_registered(register, spec, message):
    wind_types(), metric_names()  # discovered first, so that "steady" is taken
    with pytest.raises(ValueError) as info:
        register(spec)
    assert str(info.value) == message
    assert {"a b", "", "toy_untagged"}.isdisjoint(controller_types() + wind_types())
    assert "x-y" not in metric_names()


def test_a_metric_refused_by_its_check_is_left_out():
    with registered_metric(_metric("toy_first")):
        with pytest.raises(ValueError, match=r"^metric 'toy_second': figure 'toy_key_m' collides with the figure of "
                                             r"metric 'toy_first' 'toy_key_m'$"):
            register_metric(_metric("toy_second"))
        assert "toy_second" not in metric_names() and "toy_first" in metric_names()
        with pytest.raises(ValueError, match=r"^metric 'toy_first' is registered already$"):
            register_metric(_metric("toy_first"))
    assert "toy_first" not in metric_names()


def test_unknown_names_list_the_choices():
    with pytest.raises(ValueError) as info:
        controller_spec("nosuch")
    assert str(info.value) == f"unknown controller type 'nosuch'; one of {', '.join(controller_types())}"
    assert "policy" not in controller_types() and "policy" in controller_types(adapters=True)  # laws listed only
    with pytest.raises(ValueError) as info:
        wind_spec("nosuch")
    assert str(info.value) == f"unknown wind type 'nosuch'; one of {', '.join(wind_types())}"


def test_a_spec_registered_for_a_block_is_gone_after_it_even_on_an_error():
    with pytest.raises(RuntimeError), registered_wind(CALM):
        assert wind_types()[-1] == "toy_calm" and isinstance(parse_wind({"type": "toy_calm"}), _Calm)
        raise RuntimeError
    assert "toy_calm" not in wind_types()
    with pytest.raises(FieldError, match=r"type: must be one of one_minus_cosine, steady, step, shear.*got 'toy_calm'"):
        parse_wind({"type": "toy_calm"})
    with pytest.raises(FieldError, match=r"must be a mapping with a 'type'"):
        parse_wind(3)
