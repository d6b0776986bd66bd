site_name: DAA workbench
site_description: Reproducible collision detect-and-avoid research for aircraft, UAV ground risk and ships
docs_dir: docs
site_dir: site
strict: true
exclude_docs: |
  results/generated/
extra_css:
  - stylesheets/extra.css
theme:
  name: material
  features:
    - navigation.sections
    - content.code.copy
plugins:
  - search
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: [.]
          options:
            docstring_style: numpy   # Parameters / Returns / Attributes sections; prose with equations elsewhere
            show_source: false
            show_signature_annotations: true
            members_order: source
            filters: ["!^_"]
markdown_extensions:
  - tables
  - admonition
  - toc:
      permalink: true
  - pymdownx.superfences
  - pymdownx.arithmatex:
      generic: true
  - pymdownx.snippets:
      check_paths: true
      dedent_subsections: true   # a section of a file (--8<-- "file:name") shown from its own indentation
nav:
  - Home: index.md
  - Getting started: getting-started.md
  - User guide:
      - Commands by kind: guide/commands.md
      - Configuration and outputs: guide/configuration.md
      - Sweeps and clusters: guide/sweeps.md
      - DAA safety over an encounter model: guide/safety.md
  - How-to:
      - Add a scenario or a vehicle: howto/scenario.md
      - Add an air resolver: howto/resolver.md
      - Add a sea planner: howto/planner.md
      - Add a table to the paper index: howto/paper_table.md
  - Models and choices: models.md
  - API reference:
      - Aircraft models: reference/models-air.md
      - Ground-risk models: reference/models-ground.md
      - Ship models: reference/models-sea.md
      - Config schemas and checks: reference/config.md
      - Readers of external formats: reference/formats.md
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
      - DAA safety, encounter model: results/safety.md
      - Reliability: results/reliability.md
  - Notes and disagreements: notes.md
