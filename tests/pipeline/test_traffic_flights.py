"""Traffic from a flight-plan CSV (scenario=traffic_flights): flown with the FTS guidance, crossing
flights alert, and a malformed file is one line naming what is wrong."""

import pandas as pd
import pytest

from tests.helpers import run_cli_here, run_pipeline

pytestmark = pytest.mark.slow  # runs the pipeline (python run.py or in-process): not in the fast subset

FLIGHTS = """id,type,t_start_s,lat_deg,lon_deg,alt_ft,tas_kt
A1,b738,0,36.0,127.0,33000,450
A1,b738,0,36.0,128.0,33000,450
B2,a320,0,35.6,127.5,33000,440
B2,a320,0,36.4,127.5,33000,440
C3,b788,60,36.5,127.0,35000,480
C3,b788,60,37.2,128.2,35000,480
"""


def test_crossing_flight_plans_lose_well_clear_and_the_late_one_starts_late(tmp_path_factory):
    path = tmp_path_factory.mktemp("plans") / "flights.csv"
    path.write_text(FLIGHTS)
    run, _ = run_pipeline(
        tmp_path_factory, "flights", "scenario=traffic_flights", f"scenario.flights={path}", "scenario.duration_s=600"
    )
    m = pd.read_csv(run / "tables" / "traffic_flights_metrics.csv").set_index("metric")
    assert m.loc["flights", "value"] == 3 and m.loc["aircraft airborne at once (most)", "value"] == 3
    assert m.loc["LoWC pair episodes", "value"] == 1  # A1 and B2 cross at the same point and time
    over = pd.read_csv(run / "results" / "traffic_alerts_over_time.csv")
    assert over.pairs_lowc.max() == 1
    # each flight lands at its last waypoint: route length / TAS = 48.6 nmi / 450 kt + 48.0 / 440 + 71.4 / 480
    # (389 + 393 + 535 s), C3 from its take-off at 60 s -- not 3 x 600 s
    assert m.loc["flight hours", "value"] == pytest.approx((389 + 393 + 535) / 3600, abs=0.01)


@pytest.mark.parametrize(
    "text,words",
    [
        ("id,type,lat_deg\nA,b738,1\n", ["missing column", "t_start_s"]),
        (FLIGHTS.replace("36.4,127.5", "96.4,127.5"), ["line 5", "lat_deg", "[-90, 90]"]),
        (FLIGHTS.replace("C3,b788,60,37.2", "C3,b788,70,37.2"), ["flight C3", "one t_start_s"]),
        (FLIGHTS.replace("b788", "zz99"), ["scenario.flights", "C3: zz99", "OpenAP"]),
        ("id,type,t_start_s,lat_deg,lon_deg,alt_ft,tas_kt\nA,b738,0,36,127,33000,450\n", ["flight A", "two waypoints"]),
    ],
)
def test_a_bad_flights_file_is_one_line(tmp_path, text, words):
    path = tmp_path / "bad.csv"
    path.write_text(text)
    proc, out = run_cli_here(tmp_path, "scenario=traffic_flights", f"scenario.flights={path}")
    assert proc.returncode == 2
    line = proc.stderr.strip().splitlines()[-1]
    assert line.startswith("error:") and all(w in line for w in words), line
    assert not out.exists()
