site_name: DAA workbench
site_description: Reproducible collision detect-and-avoid research for aircraft, UAV ground risk and ships
docs_dir: docs
site_dir: site
strict: true
theme:
  name: material
  features:
    - navigation.sections
    - content.code.copy
markdown_extensions:
  - tables
  - admonition
  - toc:
      permalink: true
  - pymdownx.superfences
  - pymdownx.arithmatex:
      generic: true
nav:
  - Home: index.md
  - Getting started: getting-started.md
  - User guide:
      - Commands by kind: guide/commands.md
      - Configuration and outputs: guide/configuration.md
      - Sweeps and clusters: guide/sweeps.md
  - How-to:
      - Add a scenario or a vehicle: howto/scenario.md
      - Add an air resolver: howto/resolver.md
  - Models and choices: models.md
  - Architecture: architecture.md
  - Results:
      - Overview: results/index.md
      - Every table and figure: results/paper.md
      - Agreement with DAIDALUS: results/daidalus.md
      - Detection at scale: results/detection.md
      - Guidance bands: results/bands.md
      - Thesis resolution: results/thesis.md
      - Thesis cases, nominal: results/nominal.md
      - Ground risk: results/ground.md
      - Ships: results/sea.md
      - Traffic at scale: results/traffic.md
      - Reliability: results/reliability.md
  - Notes and disagreements: notes.md
