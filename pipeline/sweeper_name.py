"""The name Hydra builds the project's sweeper by (``hydra/sweeper=validating``).

Declared in the driver so that the sweep tools (:mod:`pipeline.aggregate`) can tell a sweep whose jobs
the sweeper already validates without importing the plug-in; the plug-in reads it from here, so the
imports between the two packages run one way (``hydra_plugins`` -> ``pipeline``).  This module
imports nothing: the plug-in is imported at every start of Hydra."""

TARGET = "hydra_plugins.daa_workbench.sweeper.ValidatingSweeper"
