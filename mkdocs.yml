site_name: sb3-maddpg
site_description: MADDPG for network-wide adaptive traffic signal control in SUMO, as a Stable-Baselines3 extension
docs_dir: docs
strict: true

theme:
  name: material
  features:
    - content.code.copy
    - navigation.sections
    - navigation.top
    - search.suggest

nav:
  - Home: index.md
  - Getting started: getting-started.md
  - Environments: environments.md
  - MADDPG: maddpg.md
  - Baselines: baselines.md
  - Metrics: metrics.md
  - Results: results.md
  - Ablations: ablations.md
  - Training speed: speed.md
  - Your own network: own-network.md
  - One default: defaults.md
  - Reliability: reliability.md
  - CLI reference: cli.md
  - Contributing: contributing.md
  - API reference: api.md
  - Changelog: changelog.md

# hooks/ holds the build's Python hooks (not pages): the CLI reference is generated from the
# argument parser, the result tables from the committed result files in results/data/.
exclude_docs: |
  hooks/

hooks:
  - docs/hooks/cli_reference.py
  - docs/hooks/results.py

validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn
  nav:
    omitted_files: warn
    not_found: warn

markdown_extensions:
  - admonition
  - attr_list
  - tables
  - toc:
      permalink: true
  - pymdownx.highlight
  - pymdownx.superfences
  - pymdownx.snippets:
      base_path: ["."]
      check_paths: true

plugins:
  - search
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: ["."]
          options:
            docstring_style: sphinx
            # The code's docstrings use Sphinx's ``:param:`` lines without types (the type hints carry
            # them): no warnings for missing types or style; a missing object still fails the build.
            docstring_options:
              warnings: false
            show_source: false
            show_root_heading: true
            show_root_full_path: true
            show_signature_annotations: true
            separate_signature: true
            members_order: source
            filters: ["!^_"]
            merge_init_into_class: true
