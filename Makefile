# The two set-up commands of the README: `make book` and `make test`.
# Both install what they need first (a virtual environment with the pinned packages;
# `make test` also Debian's chromium for the browser tests).
PYTHON ?= python3
VENV   ?= .venv
PY     := $(VENV)/bin/python
SITE   := _build/html

.PHONY: book test pdf install chromium serve bench clean

$(VENV)/.installed: requirements.txt pyproject.toml
	@echo "==> creating $(VENV) and installing the pinned packages (requirements.txt)"
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -r requirements.txt
	$(PY) -m pip install --quiet --no-deps -e .
	@touch $@

install: $(VENV)/.installed

chromium:
	@command -v chromium >/dev/null 2>&1 || { \
	  echo "==> installing Debian's chromium for the browser tests"; \
	  SUDO=$$( [ "$$(id -u)" = 0 ] || echo sudo ); \
	  $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq chromium; }

book: install
	@echo "==> building the book: every page is executed, warnings are errors"
	CAGD_FIGURES=static $(VENV)/bin/jupyter-book build . --all -W --keep-going
	@echo "==> the book is in $(SITE)/index.html"
	@echo "    serve it with: $(PY) -m http.server -d $(SITE) -b 127.0.0.1 8000"
	@echo "    then open http://127.0.0.1:8000/"

test: install chromium
	@echo "==> running every test: cagd, figures, the book build, the site and JupyterLab in Chromium"
	$(PY) -m pytest

pdf: book chromium
	@echo "==> printing the book to one PDF with the installed chromium (figures in their default state)"
	$(PY) tools/print_book.py

serve:
	$(PY) -m http.server -d $(SITE) -b 127.0.0.1 8000

bench: install
	$(PY) benchmarks/bench_evaluate.py
	$(PY) benchmarks/bench_curves.py
	$(PY) benchmarks/bench_triangles.py
	$(PY) benchmarks/bench_import.py
	$(PY) benchmarks/bench_copositive.py

clean:
	rm -rf _build
