# boomsim's docs site: `make docs` builds it into site/ (strict: a broken link fails).
site_name: boomsim
site_description: Boomerang flight simulation — the paper's model and a 6-DOF blade-element model
docs_dir: docs
site_dir: site
strict: true
theme:
  name: material
  features:
    - navigation.sections
    - search.highlight
plugins:
  - search
  - mkdocstrings:
      handlers:
        python:
          paths: [src]
          options:
            docstring_style: numpy
            show_source: false
            show_root_heading: true
            members_order: source
markdown_extensions:
  - tables
  - toc:
      permalink: true
  - admonition
nav:
  - Home: index.md
  - Conventions: conventions.md
  - The paper:
      - Equations: paper-equations.md
      - Figures reproduced: paper-reproduction.md
      - Reference boomerangs: reference-boomerangs.md
  - Models:
      - The two flight models: model.md
      - Blade-element kernel: bet.md
      - Sections and polars: airfoil.md
      - Your planform: planform.md
  - Using boomsim:
      - A worked design: design-example.md
      - Studies: studies.md
      - Optimising a design: optimize.md
      - Tuning advice: advise.md
      - Fitting a track: fitting.md
      - Browser app: web.md
      - Reports and notebooks: reports.md
  - Validation:
      - Validation: validation.md
      - Aerodynamic reference: validation-aero.md
  - Development:
      - Testing: testing.md
      - Architecture: architecture.md
  - API reference:
      - api/index.md
      - Simulate and configs: api/simulate.md
      - Flights: api/flight.md
      - Presets: api/presets.md
      - Averaged coefficients: api/aero.md
      - Sections: api/airfoil.md
      - Studies: api/studies.md
