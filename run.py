"""Entry point: ``python run.py [overrides]`` (``-m`` for a multirun sweep)."""
import hydra
from omegaconf import DictConfig

from config import experiment
from pipeline import app

experiment.register()


@hydra.main(version_base="1.3", config_path="conf", config_name="config")
def _main(cfg: DictConfig):
    return app.execute(cfg)


def cli() -> None:
    """Console entry point of an installed package (``daa-run [overrides]``)."""
    app.main(_main)


if __name__ == "__main__":
    cli()
