site_name: kinopt
site_description: Robot-arm inverse kinematics and motion planning as non-convex optimization
repo_name: kinopt
docs_dir: docs
strict: true
theme:
  name: material
  features:
    - navigation.sections
    - content.code.copy
nav:
  - Home: index.md
  - Inverse kinematics: ik.md
  - Whole robots and task stacks: tasks.md
  - Motion planning: planning.md
  - Constrained solvers: constrained.md
  - Among obstacles: obstacles.md
  - Model predictive control: mpc.md
  - The viewer: viewer.md
  - Command line: cli.md
  - The seed: seed.md
  - Speed: speed.md
  - Architecture: architecture.md
  - API reference:
      - api/index.md
      - api/results.md
      - api/models.md
      - api/ik.md
      - api/analytic.md
      - api/tasks.md
      - api/collision.md
      - api/planning.md
      - api/control.md
      - api/optimize.md
      - api/formats.md
      - api/pictures.md
      - api/seed.md
markdown_extensions:
  - admonition
  - tables
  - toc:
      permalink: true
  - pymdownx.superfences
  - pymdownx.highlight
plugins:
  - search
  - mkdocstrings:
      handlers:
        python:
          paths: [src]
          options:
            extensions:
              - docs/griffe_roles.py:SphinxRoles
            docstring_style: google
            docstring_options:
              warn_unknown_params: false  # ("a, b: ..." documents two parameters at once)
              warn_missing_types: false  # (the types are the signature's annotations)
            filters: public
            show_root_heading: true
            show_root_full_path: true
            show_source: false
            show_signature_annotations: true
            separate_signature: true
            members_order: source
            heading_level: 2
