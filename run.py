"""Entry point: ``python run.py [overrides]`` (``-m`` for a multirun sweep)."""

import os
from pathlib import Path

import hydra
from omegaconf import DictConfig

from config import experiment
from pipeline import app

experiment.register()
# after a Ctrl-C the joblib launcher's resource tracker (a process of its own) reports the semaphores of the
# workers it saw stopped; the launching process already said what was interrupted, in one line
os.environ.setdefault("PYTHONWARNINGS", "ignore::UserWarning:multiprocessing.resource_tracker")
# launchers that start fresh interpreters for their jobs (submitit local / SLURM) import the project there too
os.environ["PYTHONPATH"] = os.pathsep.join(
    p for p in (str(Path(__file__).resolve().parent), os.environ.get("PYTHONPATH")) if p
)


@hydra.main(version_base="1.3", config_path="conf", config_name="config")
def _main(cfg: DictConfig):
    return app.execute(cfg)


def cli() -> None:
    """Console entry point of an installed package (``daa-run [overrides]``)."""
    app.main(_main)


if __name__ == "__main__":
    cli()
