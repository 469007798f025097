# The documentation site: `mkdocs build --strict --site-dir /tmp/site` (tests/test_docs.py builds it;
# --strict turns every warning, such as a link to a missing page or anchor, into an error).
site_name: swarm-env
site_description: A multi-agent RL environment for swarm formation control of small mobile robots
docs_dir: docs
# Outside the repository by default, so a build never leaves files in the tree.
site_dir: /tmp/swarm-env-site
# The experiments' generated tables under results/ are linked from the pages, not listed in the nav.
not_in_nav: |
  /results/**/*.md
theme:
  name: mkdocs
markdown_extensions:
  - toc:
      permalink: true
  - tables
  - fenced_code
validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn
nav:
  - Home: index.md
  - Getting started:
      - Concepts: concepts.md
      - Install: install.md
      - "Tutorial 1: a controller": tutorials/controller.md
      - "Tutorial 2: a first policy": tutorials/first_policy.md
      - Using the environment: usage.md
      - Your own task: tasks.md
  - Reference:
      - The environment's contract: environment.md
      - Observation: observation.md
      - Infos: infos.md
      - Configuration: config.md
      - Discrete actions: actions.md
      - Messages over the radio: messages.md
      - Robot types: robot_types.md
      - Architecture: architecture.md
  - Results:
      - Results: results.md
      - Mechanisms: mechanisms.md
      - Learned schedules: schedules.md
      - Training: training.md
      - Benchmarks: benchmarks.md
      - Safety: safety.md
  - Design notes:
      - The potential-field controller: potential_field.md
      - The low level: lowlevel.md
      - Robustness: robustness.md
      - Testing: testing.md
  - Archive:
      - Earlier releases: archive/index.md
      - Training history: archive/training_history.md
