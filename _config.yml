# Jupyter Book 1.x configuration (https://jupyterbook.org/en/stable/customize/config.html)
title: "From Bernstein to Bézier"
author: "The From Bernstein to Bézier authors"
copyright: "2026"
logo: ""
only_build_toc_files: true
exclude_patterns: [".venv", "_build", "**.ipynb_checkpoints", "README.md", "benchmarks", "tests", ".github", ".pytest_cache", ".hypothesis", "cagd", "*.egg-info"]

execute:
  execute_notebooks: force   # every page is executed on every build
  timeout: 300
  allow_errors: false        # an exception in a page fails the build

parse:
  myst_enable_extensions: [dollarmath, amsmath, colon_fence, deflist, substitution]

bibtex_bibfiles:
  - book/references.bib

html:
  favicon: book/assets/favicon.svg
  use_repository_button: false
  use_issues_button: false
  use_edit_page_button: false
  home_page_in_navbar: true
  extra_footer: |
    <p>Text: CC BY 4.0. Code: MIT. Built from the sources of Chang Gengzhe (1995) and Kevin Štampar (2024).</p>

launch_buttons:
  notebook_interface: jupyterlab
  thebe: false
  binderhub_url: ""

sphinx:
  local_extensions:
    cagd_assets: book/_ext
    cagd_checked: book/_ext
    cagd_figures: book/_ext
    cagd_notebooks: book/_ext
  extra_extensions:
    - sphinx_proof
  config:
    html_static_path: ["book/assets"]
    html_css_files: ["cagd.css"]
    html_theme_options:
      use_download_button: false
      navigation_with_keys: false
    html_show_copyright: true
    html_context:
      default_mode: light   # an explicit mode: otherwise the theme logs "invalid theme mode"
    nb_execution_show_tb: true
    nb_execution_raise_on_error: true
    proof_minimal_theme: false
    bibtex_reference_style: author_year
    suppress_warnings: []
