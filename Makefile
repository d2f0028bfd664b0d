# gridnav: `make demo` (the seed experiments) and `make test` (ctest + pytest) do all set-up themselves
# on a fresh Debian 12 machine: missing apt packages, the .venv, the package and the C++ tests.
SHELL := /bin/bash
PYTHON ?= python3
VENV ?= .venv
VPY := $(VENV)/bin/python
BUILD ?= build/cpp
JOBS ?= $(shell nproc)
SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

# Debian packages the build and the tests need (installed only when missing).
APT_PACKAGES := build-essential libeigen3-dev liboctomap-dev libgtest-dev
# A Debian system Python needs its venv and headers packages; a pyenv/conda Python has them.
ifeq ($(shell $(PYTHON) -c 'import sys; print(sys.prefix)' 2>/dev/null),/usr)
APT_PACKAGES += python3-venv python3-dev
endif

.PHONY: all deps venv install cpp test test-cpp test-python demo bench clean

all: test

deps:
	@missing=""; for p in $(APT_PACKAGES); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "apt: installing$$missing"; \
	  $(SUDO) apt-get update -qq && DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq $$missing; \
	fi

$(VENV)/.stamp-base:
	$(PYTHON) -m venv $(VENV)
	$(VPY) -m pip install -q --upgrade pip
	$(VPY) -m pip install -q "scikit-build-core>=0.10" "pybind11>=2.12" cmake ninja numpy
	touch $@

venv: deps $(VENV)/.stamp-base

# The Python package with its test extras (incremental: scikit-build-core keeps build/<wheel tag>).
install: venv
	$(VPY) -m pip install -q --no-build-isolation ".[test]"

# The C++ library and its GoogleTest tests.
cpp: venv
	$(VENV)/bin/cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release -DGRIDNAV_BUILD_TESTS=ON \
	  -DCMAKE_MAKE_PROGRAM=$(abspath $(VENV))/bin/ninja > /dev/null
	$(VENV)/bin/cmake --build $(BUILD) -j $(JOBS)

test-cpp: cpp
	$(VENV)/bin/ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

test-python: install
	$(VPY) -m pytest -q tests/python

# Runs both suites and fails when either fails.
test: install cpp
	@rc=0; \
	$(VENV)/bin/ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS) || rc=1; \
	$(VPY) -m pytest -q tests/python || rc=1; \
	exit $$rc

demo: install
	$(VENV)/bin/gridnav demo --out results

bench: install
	$(VPY) -m pip install -q pyastar2d pathfinding
	$(VPY) bench/bench_astar.py

clean:
	rm -rf build $(VENV) results
