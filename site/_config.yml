# Jupyter Book 1.x configuration of the static HTML edition (`make site`, tools/build_site.py).
# The table of contents, the front page's chapter list and the figure index are generated from
# the notebooks and the registry (cvlib/book.py) at every build; this file holds what is fixed.
title: "Ballard & Brown, Computer Vision — executable"
author: "the contributors"
copyright: ""
only_build_toc_files: true
exclude_patterns: ["_build", "**.ipynb_checkpoints"]

# Built from the outputs stored in the notebooks (nbval verifies them in `make test`):
# the site build never runs a kernel.
execute:
  execute_notebooks: "off"

html:
  use_repository_button: false
  use_issues_button: false
  use_edit_page_button: false
  use_multitoc_numbering: false
  home_page_in_navbar: true
  extra_footer: "Built from the notebooks' stored outputs by <code>make site</code>."

launch_buttons:
  notebook_interface: "jupyterlab"
  binderhub_url: ""
  jupyterhub_url: ""
  thebe: false
  colab_url: ""

parse:
  myst_enable_extensions: ["amsmath", "dollarmath", "colon_fence", "deflist", "html_image"]

sphinx:
  config:
    html_static_path: ["_static"]
    html_css_files: ["cvlib-site.css"]
    html_show_copyright: false
    html_last_updated_fmt: null
    html_show_sourcelink: false
    # MathJax from the site itself (tools/build_site.py copies jupyter-server-mathjax's MathJax
    # 2.7 into _static/mathjax): the pages typeset their mathematics with no network.
    mathjax_path: "mathjax/MathJax.js?config=TeX-AMS-MML_HTMLorMML-full"
    mathjax2_config:
      tex2jax:
        inlineMath: [["\\(", "\\)"]]
        displayMath: [["\\[", "\\]"]]
        processEscapes: true
        processEnvironments: true
        processClass: "math|output_area"
        ignoreClass: "tex2jax_ignore|mathjax_ignore"
      "HTML-CSS":
        availableFonts: ["STIX-Web"]
        preferredFont: "STIX-Web"
        webFont: "STIX-Web"
        imageFont: null
      "fast-preview":
        disabled: true
      messageStyle: "none"
    # text/markdown outputs (cvlib.plot.table, cvlib.plot.source) hold tables and code fences
    nb_render_markdown_format: "myst"
    nb_merge_streams: true
    html_theme_options:
      repository_url: ""
      use_download_button: true
      use_fullscreen_button: false
      show_navbar_depth: 1
      show_toc_level: 2
      navigation_with_keys: false
