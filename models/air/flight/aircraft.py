"""Aircraft performance envelope, backed by OpenAP.

The thesis flew a BADA model (licence-bound).  OpenAP (Sun et al., open
data) supplies the type's limits instead:

* maximum speed  V_max(h) = min( TAS(VMO, h), TAS(MMO, h) )   (``prop``)
* minimum speed  V_min(h) = TAS(CAS_final-approach,min, h)   (``WRAP``)
* maximum climb rate   = WRAP climb_vs_concas "maximum"
* maximum descent rate = |WRAP descent_vs_concas "minimum"|
* ceiling              = ``prop`` ceiling

The bank limit (airliner ~25 deg) and the longitudinal acceleration limit
are not in OpenAP; they come from the vehicle config.  Every value above can
be overridden there (a fixed TAS override replaces the altitude-dependent
limit).
"""

from __future__ import annotations

import importlib.util
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np


@lru_cache(maxsize=None)
def available_types() -> tuple[str, ...]:
    """The aircraft types OpenAP has a performance file for (``openap/data/aircraft/*.yml``, the
    list ``openap.prop.available_aircraft()`` gives), read without importing the ``openap``
    package: its import (scipy.signal, its filters) costs seconds that checking a config must not
    pay (``tests/models/test_aircraft.py`` keeps the two lists equal).

    Returns
    -------
    tuple of str
        The type codes, sorted.
    """
    spec = importlib.util.find_spec("openap")
    if spec is None or not spec.submodule_search_locations:
        raise ImportError("openap is not installed (pip install -e .)")
    folder = Path(spec.submodule_search_locations[0]) / "data" / "aircraft"
    return tuple(sorted(p.stem for p in folder.glob("*.yml")))


@dataclass(frozen=True)
class Performance:
    """Envelope in SI.  ``v_min_tas``/``v_max_tas`` fixed overrides or NaN."""

    type: str
    vmo_cas: float  # m/s
    mmo: float
    v_min_cas: float  # m/s
    v_min_tas: float  # m/s or NaN
    v_max_tas: float  # m/s or NaN
    max_climb: float  # m/s, > 0
    max_descent: float  # m/s, > 0
    ceiling: float  # m
    max_bank: float  # rad
    max_accel: float  # m/s^2

    def speed_limits(self, h):
        """(V_min, V_max) true airspeed (m/s) at altitude h (m)."""
        from openap import aero  # lazy: start-up (openap about 2.5 s to import), only this path needs it

        h = np.asarray(h, dtype=float)
        vmax = np.minimum(aero.cas2tas(self.vmo_cas, h), aero.mach2tas(self.mmo, h))
        vmin = aero.cas2tas(self.v_min_cas, h)
        if np.isfinite(self.v_max_tas):
            vmax = np.full_like(h, self.v_max_tas)
        if np.isfinite(self.v_min_tas):
            vmin = np.full_like(h, self.v_min_tas)
        return vmin, vmax


def from_openap(
    type_code: str,
    *,
    max_bank: float,
    max_accel: float,
    v_min_tas=None,
    v_max_tas=None,
    max_climb=None,
    max_descent=None,
    ceiling=None,
) -> Performance:
    """Build the envelope of an OpenAP type, SI overrides taking precedence.

    Parameters
    ----------
    type_code : str
        The OpenAP type (ICAO code, any case); KeyError when OpenAP has none.
    max_bank : float
        Bank limit (rad; not in OpenAP).
    max_accel : float
        Longitudinal acceleration limit (m/s^2; not in OpenAP).
    v_min_tas, v_max_tas : float, optional
        TAS limits (m/s); None: OpenAP's minimum final-approach CAS and min(VMO, MMO), converted
        at each altitude.
    max_climb, max_descent : float, optional
        Vertical-rate limits (m/s); None: OpenAP WRAP's climb / descent maxima.
    ceiling : float, optional
        Ceiling (m); None: OpenAP's.

    Returns
    -------
    Performance
        The type's envelope (SI).
    """
    from openap import WRAP, aero, prop  # lazy: start-up (openap about 2.5 s to import), only this path needs it

    code = type_code.lower()
    if code not in available_types():
        raise KeyError(code)
    ac = prop.aircraft(code)
    wrap = WRAP(code)
    nan = float("nan")
    return Performance(
        type=code,
        vmo_cas=ac["vmo"] * aero.kts,
        mmo=ac["mmo"],
        v_min_cas=wrap.finalapp_vcas()["minimum"],
        v_min_tas=nan if v_min_tas is None else float(v_min_tas),
        v_max_tas=nan if v_max_tas is None else float(v_max_tas),
        max_climb=float(wrap.climb_vs_concas()["maximum"] if max_climb is None else max_climb),
        max_descent=float(-wrap.descent_vs_concas()["minimum"] if max_descent is None else max_descent),
        ceiling=float(ac["ceiling"] if ceiling is None else ceiling),
        max_bank=float(max_bank),
        max_accel=float(max_accel),
    )
