"""Browser tests: the book in JupyterLab and the static site, in headless Chromium."""
