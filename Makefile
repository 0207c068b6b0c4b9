# kbsearch: the map of commands.  `make setup` then `make test`.
VENV   ?= .venv
PY     := $(VENV)/bin/python
APT    := $(shell command -v apt-get 2>/dev/null)
SUDO   := $(shell [ "$$(id -u)" = 0 ] || echo sudo)
# Debian packages: SWI-Prolog with semweb, Mesa's EGL/OSMesa for MuJoCo's
# offscreen rendering, and Java for the HermiT reasoner that owlready2 runs.
DEBS   := swi-prolog-nox libegl1 libgl1-mesa-dri libosmesa6

.PHONY: setup system-deps venv test test-prolog bench evaluation lint format repl clean

setup: system-deps venv

system-deps:
ifeq ($(APT),)
	@command -v swipl >/dev/null || { echo "setup: no apt-get; install SWI-Prolog >= 9 by hand" >&2; exit 2; }
else
	@missing=""; for p in $(DEBS); do dpkg -s $$p >/dev/null 2>&1 || missing="$$missing $$p"; done; \
	command -v java >/dev/null || missing="$$missing default-jre-headless"; \
	if [ -n "$$missing" ]; then \
	  echo "setup: installing$$missing"; \
	  $(SUDO) apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq --no-install-recommends $$missing; \
	else echo "setup: system packages present"; fi
endif

venv:
	@[ -x $(PY) ] || python3 -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	$(PY) -m pip install -q -e '.[dev]'
	$(PY) -m kbsearch.doctor

test:
	$(VENV)/bin/pytest -q

test-prolog:
	swipl -g kb_test_all -t halt kb/tests.pl

bench:
	$(VENV)/bin/kbsearch bench all

# The paper's evaluation, regenerated: the mission sweep (goes on where it stopped), then
# its tables and figures beside results/missions.jsonl.
evaluation:
	$(VENV)/bin/kbsearch bench --suite paper --strategies planned,planned-paper,reactive,frontier \
	  --trials 5 --jobs 2 --out results --resume
	$(VENV)/bin/kbsearch report results/missions.jsonl
	$(VENV)/bin/kbsearch bench --suite search \
	  --strategies planned,planned-paper,planned-no-branch,reactive \
	  --trials 3 --jobs 2 --out results/search --resume
	$(VENV)/bin/kbsearch report results/search/missions.jsonl

lint:
	$(VENV)/bin/ruff check src tests
	$(VENV)/bin/ruff format --check src tests

format:
	$(VENV)/bin/ruff format src tests

repl:
	$(VENV)/bin/kbsearch repl

clean:
	rm -rf $(VENV) build dist .pytest_cache results
