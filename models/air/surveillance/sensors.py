"""Surveillance sensors: what the ownship measures of an intruder, when, and how well.

A sensor reports the intruder every ``update`` seconds (each report kept with ``p_detect``) while it
is inside the sensor's coverage: within ``range_max`` of the ownship and, for a sensor on the
ownship, inside its field of regard (azimuth relative to the ownship's track within +-``az_half``,
elevation within +-``el_half``).  Reports are Gaussian, and each carries its covariance R:

* ``adsb`` -- the intruder's own position and velocity (ENU), errors from its NACp / NACv
  categories: a 95 % horizontal bound B gives sigma = B / 2.4477 per axis (the 95 % radius of a
  circular normal, sqrt(-2 ln 0.05) sigma); altitude and vertical rate with their own sigmas; the
  report describes the state ``latency`` s earlier (x(t - L) = x(t) - L v(t), not compensated).
  With ``tau`` the horizontal errors are a first-order Gauss-Markov process, e(t + dt) = phi e(t) +
  sqrt(1 - phi^2) sigma w, phi = exp(-dt / tau), stationary from the first step (DO-365 Appendix Q
  as DEGAS's ``SC228_AdsbModel`` flies it: tau 300 s, so that over an encounter the error is nearly a
  bias); with ``alt_quantum`` the reported altitude is rounded to it (R: its q^2 / 12); a due report
  arrives with ``p_detect`` within ``near_range`` and ``p_detect_far`` beyond.
* ``radar`` -- an air-to-air radar on the ownship: slant range, azimuth and elevation with sigmas
  (sigma_r, sigma_az, sigma_el), converted to an ENU relative position; R = J diag(sigma^2) J^T,
  J the Jacobian of the conversion at the report.
* ``active`` -- active (transponder) surveillance: slant range (good), bearing (poor) and the
  intruder's reported altitude; the horizontal range from the slant range and the altitude
  difference; R as for the radar in the horizontal plane, the altitude sigma vertically.

Radar and active reports may carry biases (DO-365 Appendix Q as DEGAS's ``SC228_RadarModel`` and
``SC228_ActiveSurveillanceModel`` draw them in ``prepareProperties``): a range, bearing and elevation
error drawn once per encounter uniformly on [-b, b] (b(2u - 1), u uniform) with b = ``bias_range``,
``bias_az``, ``bias_el``, and a fixed ``range_offset``, added to every report of it; R then holds
sigma^2 + b^2 (DEGAS's reported covariance).  No report comes closer than ``min_range``.  With
``tau`` the range error is a first-order Gauss-Markov process as the ADS-B errors are (DEGAS's
coloured noise).  The bearing error's sigma may depend on where the intruder is (DEGAS's active
surveillance: ``sigma_az_nose`` for a relative bearing in [-``nose_half``, ``nose_half``), ``sigma_az``
elsewhere), and with ``az_clip`` it is clipped to +-``az_clip`` sigmas.  The field of regard in
elevation may be tilted: +-``el_half`` about ``el_tilt`` (negative: below the horizon).

With ``altimetry`` (ADS-B and active surveillance) the intruder's reported altitude carries a
barometric bias drawn once per encounter, and the ownship's own altitude one (folded into the
report: the DAA sees relative altitudes), both from ICAO Annex 10's table as DEGAS's TSAA altitude
model draws them (:mod:`models.air.surveillance.altimetry`: the layer of each aircraft's first
altitude, lambda_1 for the ownship, the p_1 mixture for the intruder), before the report is
rounded to ``alt_quantum``.

The ownship's own navigation is taken as exact.  Reports are (T, n, m) arrays, NaN where there is
none.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from models.air.surveillance import altimetry

SIGMA_95 = float(np.sqrt(-2.0 * np.log(0.05)))  # 95 % radius of a circular normal, in sigmas (2.4477)


@dataclass(frozen=True)
class Sensor:
    """One sensor, SI (m, m/s, rad, s)."""

    kind: str  # adsb | radar | active
    update: float  # s between reports
    latency: float  # s (adsb: the report's age, not compensated)
    range_max: float  # m, coverage (inf: unlimited)
    az_half: float  # rad, half width of the field of regard about the ownship's track (pi: all round)
    el_half: float  # rad, half height of the field of regard (pi/2: all)
    p_detect: float  # probability that a due report arrives
    sigma_pos_h: float = 0.0  # adsb, per horizontal axis
    sigma_pos_v: float = 0.0  # adsb altitude; active: the reported altitude
    sigma_vel_h: float = 0.0  # adsb, per horizontal axis
    sigma_vel_v: float = 0.0  # adsb vertical rate
    sigma_range: float = 0.0  # radar, active (slant range)
    sigma_az: float = 0.0  # radar, active (bearing)
    sigma_el: float = 0.0  # radar
    tau: float = 0.0  # adsb: s, Gauss-Markov correlation of the horizontal errors (0: white)
    alt_quantum: float = 0.0  # adsb: m, the reported altitude's step (0: not rounded)
    near_range: float = float("inf")  # adsb: m, p_detect within it, p_detect_far beyond
    p_detect_far: float = 1.0
    bias_range: float = 0.0  # radar, active: m, half-width of a uniform range bias drawn once per encounter
    bias_az: float = 0.0  # radar, active: rad, the same for the bearing
    bias_el: float = 0.0  # radar: rad, the same for the elevation
    min_range: float = 0.0  # radar, active: m, no report closer (DEGAS's RCPR range)
    range_offset: float = 0.0  # radar, active: m, added to every range (DEGAS's Mode S active: 125 ft)
    sigma_az_nose: float = -1.0  # radar, active: rad, the bearing sigma within +-nose_half (< 0: sigma_az)
    nose_half: float = 0.0  # radar, active: rad
    az_clip: float = 0.0  # radar, active: the bearing error clipped to this many sigmas (0: not clipped)
    el_tilt: float = 0.0  # radar, active: rad, the elevation of the field of regard's centre
    altimetry: object = None  # adsb, active: an altimetry.AltimetryTable (None: exact altitudes)

    @property
    def measures_velocity(self) -> bool:
        return self.kind == "adsb"

    @property
    def dim(self) -> int:
        return 6 if self.measures_velocity else 3


def covered(s: Sensor, own: np.ndarray, intr: np.ndarray) -> np.ndarray:
    """Whether the intruder is inside the sensor's coverage: its range and its field of regard.

    Parameters
    ----------
    s : Sensor
        The sensor: its range (m) and half-angles of the field of regard in azimuth, from the
        ownship's track, and elevation (rad; pi and pi / 2 cover everything).
    own, intr : numpy.ndarray
        float (T, n, 6): x, y, z (m) and vx, vy, vz (m/s) of the ownship and the intruder.

    Returns
    -------
    numpy.ndarray
        bool (T, n): the intruder within range, azimuth and elevation (about the tilt).
    """
    d = intr[..., :3] - own[..., :3]
    horiz = np.hypot(d[..., 0], d[..., 1])
    ok = np.hypot(horiz, d[..., 2]) <= s.range_max
    if s.az_half < np.pi:
        bearing = np.arctan2(d[..., 0], d[..., 1])
        track = np.arctan2(own[..., 3], own[..., 4])
        rel = (bearing - track + np.pi) % (2 * np.pi) - np.pi
        ok &= np.abs(rel) <= s.az_half
    if s.el_half < np.pi / 2 or s.el_tilt != 0.0:
        ok &= np.abs(np.arctan2(d[..., 2], horiz) - s.el_tilt) <= s.el_half
    return ok


def _polar_to_enu(r, az, el):
    ce = np.cos(el)
    return np.stack([r * ce * np.sin(az), r * ce * np.cos(az), r * np.sin(el)], axis=-1)


def _polar_jacobian(r, az, el) -> np.ndarray:
    """d(east, north, up)/d(r, az, el), (..., 3, 3)."""
    ce, se, ca, sa = np.cos(el), np.sin(el), np.cos(az), np.sin(az)
    J = np.empty(r.shape + (3, 3))
    J[..., 0, :] = np.stack([ce * sa, r * ce * ca, -r * se * sa], axis=-1)
    J[..., 1, :] = np.stack([ce * ca, -r * ce * sa, -r * se * ca], axis=-1)
    J[..., 2, :] = np.stack([se, np.zeros_like(r), r * ce], axis=-1)
    return J


ALT_VAR_FLOOR = 0.3048**2  # m^2: DEGAS's floor on a reported altitude variance (1 ft^2)


def _gauss_markov(noise: np.ndarray, axes, dt: float, tau: float) -> None:
    """Turn white unit draws (T, n, k) into a first-order Gauss-Markov process along T, in place, on
    ``axes``: e_k = phi e_k-1 + sqrt(1 - phi^2) w_k, phi = exp(-dt / tau), stationary from e_0 = w_0."""
    phi, kick = np.exp(-dt / tau), np.sqrt(1 - np.exp(-2 * dt / tau))
    for k in range(1, noise.shape[0]):
        noise[k, :, axes] = phi * noise[k - 1, :, axes] + kick * noise[k, :, axes]


def _bearing_sigma(s: Sensor, bearing: np.ndarray, own: np.ndarray):
    """The bearing error's sigma (rad) at each report: ``sigma_az_nose`` for a relative bearing in
    [-nose_half, nose_half) from the ownship's track (DEGAS's lookup), ``sigma_az`` elsewhere."""
    if s.sigma_az_nose < 0:
        return s.sigma_az
    rel = (bearing - np.arctan2(own[..., 3], own[..., 4]) + np.pi) % (2 * np.pi) - np.pi
    return np.where((rel >= -s.nose_half) & (rel < s.nose_half), s.sigma_az_nose, s.sigma_az)


def _reported_altitude(s: Sensor, alt: np.ndarray, own: np.ndarray, intr: np.ndarray, rng) -> np.ndarray:
    """The intruder's reported altitude (T, n) relative to the ownship's exact one: with altimetry
    error, max(h + e_intruder, 0) - e_own (each bias drawn once per encounter), then rounded to the
    sensor's altitude step."""
    if s.altimetry is not None:
        e_own = altimetry.draw_bias(s.altimetry, own[0, :, 2], True, rng)
        e_int = altimetry.draw_bias(s.altimetry, intr[0, :, 2], False, rng)
        alt = np.maximum(alt + e_int, 0.0)
    if s.alt_quantum > 0:
        alt = np.round(alt / s.alt_quantum) * s.alt_quantum
    return alt - e_own if s.altimetry is not None else alt


def measure(s: Sensor, own: np.ndarray, intr: np.ndarray, dt: float, rng: np.random.Generator):
    """Reports of the intruder states ``intr`` (T, n, 6) seen from ``own`` (T, n, 6) at steps of ``dt`` s.

    A report is due every ``s.update`` s inside the coverage (:func:`covered`) and is received with
    probability ``s.p_detect``; its errors are the sensor's (ADS-B: the intruder's own position and
    velocity, delayed by its latency, with Gaussian errors; radar and active surveillance: range,
    bearing and elevation errors mapped to east / north / up).

    Parameters
    ----------
    s : Sensor
        The sensor (SI).
    own, intr : numpy.ndarray
        float (T, n, 6): the true states of the ownship and the intruder (m, m/s).
    dt : float
        Step of the states (s).
    rng : numpy.random.Generator
        The random stream of the detections and the errors.

    Returns
    -------
    tuple of numpy.ndarray
        z (T, n, dim): the reported states (m, m/s; NaN without a report; dim 6 with velocity, 3
        without) and R (T, n, dim, dim): their error covariances.
    """
    T, n = intr.shape[:2]
    every = max(1, int(round(s.update / dt)))
    due = (np.arange(T) % every == 0)[:, None] & covered(s, own, intr)
    if np.isfinite(s.near_range):
        near = np.linalg.norm(intr[..., :3] - own[..., :3], axis=-1) <= s.near_range
        due &= rng.random((T, n)) < np.where(near, s.p_detect, s.p_detect_far)
    else:
        due &= rng.random((T, n)) < s.p_detect
    if s.kind == "adsb":
        truth = intr.copy()
        truth[..., :3] -= s.latency * intr[..., 3:]
        sig = np.array([s.sigma_pos_h, s.sigma_pos_h, s.sigma_pos_v, s.sigma_vel_h, s.sigma_vel_h, s.sigma_vel_v])
        noise = rng.standard_normal((T, n, 6))
        if s.tau > 0:  # horizontal errors Gauss-Markov along each track, stationary from its first step
            _gauss_markov(noise, [0, 1, 3, 4], dt, s.tau)
        z = truth + noise * sig
        var = sig**2
        z[..., 2] = _reported_altitude(s, z[..., 2], own, intr, rng)
        if s.alt_quantum > 0:
            var[2] += s.alt_quantum**2 / 12
        R = np.broadcast_to(np.diag(var), (T, n, 6, 6)).copy()
    else:
        d = intr[..., :3] - own[..., :3]
        horiz = np.hypot(d[..., 0], d[..., 1])
        slant = np.hypot(horiz, d[..., 2])
        if s.min_range > 0:
            due &= slant >= s.min_range
        w_r = rng.standard_normal((T, n))
        if s.tau > 0:
            _gauss_markov(w_r[..., None], [0], dt, s.tau)
        r = slant + s.sigma_range * w_r
        if s.range_offset != 0.0:
            r = r + s.range_offset
        bearing = np.arctan2(d[..., 0], d[..., 1])
        sig_az = _bearing_sigma(s, bearing, own)
        e_az = sig_az * rng.standard_normal((T, n))
        if s.az_clip > 0:
            e_az = np.clip(e_az, -s.az_clip * sig_az, s.az_clip * sig_az)
        az = bearing + e_az
        el = np.arctan2(d[..., 2], horiz) + (s.sigma_el * rng.standard_normal((T, n)) if s.kind == "radar" else 0.0)
        if s.bias_range > 0 or s.bias_az > 0 or s.bias_el > 0:  # one draw per encounter, on every report
            r = r + s.bias_range * (2.0 * rng.random(n) - 1.0)
            az = az + s.bias_az * (2.0 * rng.random(n) - 1.0)
            el = el + s.bias_el * (2.0 * rng.random(n) - 1.0)
        D = np.zeros((T, n, 3, 3))
        D[..., 0, 0] = s.sigma_range**2 + s.bias_range**2 + s.range_offset**2  # DEGAS reports the offset's too
        D[..., 1, 1] = sig_az**2 + s.bias_az**2
        D[..., 2, 2] = s.sigma_el**2 + s.bias_el**2
        if s.kind == "radar":
            rel = _polar_to_enu(r, az, el)
            J = _polar_jacobian(r, az, el)
            R = J @ (D @ np.swapaxes(J, -1, -2))
        else:  # active: the reported altitude gives the vertical, the slant range the horizontal
            alt = intr[..., 2] + s.sigma_pos_v * rng.standard_normal((T, n))
            dz = _reported_altitude(s, alt, own, intr, rng) - own[..., 2]
            rh = np.sqrt(np.maximum(r * r - dz * dz, 0.0))
            rel = np.stack([rh * np.sin(az), rh * np.cos(az), dz], axis=-1)
            J2 = np.empty((T, n, 2, 2))
            J2[..., 0, 0], J2[..., 0, 1] = np.sin(az), rh * np.cos(az)
            J2[..., 1, 0], J2[..., 1, 1] = np.cos(az), -rh * np.sin(az)
            R = np.zeros((T, n, 3, 3))
            R[..., :2, :2] = J2 @ (D[..., :2, :2] @ np.swapaxes(J2, -1, -2))
            R[..., 2, 2] = max(s.sigma_pos_v**2 + s.alt_quantum**2 / 12, ALT_VAR_FLOOR)
        z = own[..., :3] + rel
    z = np.where(due[..., None], z, np.nan)
    return z, R
