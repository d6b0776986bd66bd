"""Shared test helpers: DWC thresholds as DAIDALUS ships them, config composition, traffic."""

from models import units as u
from models.wellclear import Alerter, WCVThresholds

D = 0.66 * u.NMI
PHASE_I = Alerter(
    levels=(
        WCVThresholds(D, 700 * u.FT, 35.0, 0.0, 55.0, 75.0, "NONE"),
        WCVThresholds(D, 450 * u.FT, 35.0, 0.0, 55.0, 75.0, "MID"),
        WCVThresholds(D, 450 * u.FT, 35.0, 0.0, 25.0, 55.0, "NEAR"),
    ),
    lookahead=180.0,
)


def compose_config(*overrides):
    """Compose conf/config.yaml with overrides and build the typed, validated config."""
    from hydra import compose, initialize_config_dir

    from pipeline import app, schema
    from tests.conftest import ROOT

    schema.register()
    with initialize_config_dir(config_dir=str(ROOT / "conf"), version_base="1.3"):
        return app.to_schema(compose("config", overrides=list(overrides)))


def traffic(n, density_nmi2=100.0, seed=0, climbing=0.2):
    from models.traffic import random_traffic

    return random_traffic(n, density_nmi2, seed, climbing)
