# pathbot: `make run` opens the simulator, `make test` runs every test. Both do all set-up.
SHELL := /bin/bash
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
BUILD := build/host
ROBOT_SIM := $(BUILD)/robot-sim
MAP ?= maps/m02.json
APT_PKGS := cmake g++ make libgtest-dev libasio-dev libmbedtls-dev xvfb xauth
FUZZ_SECONDS ?= 60
FUZZ_EXAMPLES ?= 20000

.PHONY: all setup sysdeps venv firmware robot-sim firmware-check run test test-fast pytest ctest lint bench fuzz clean

all: test

setup: sysdeps venv firmware

# System packages through apt-get, only when some are missing.
sysdeps:
	@missing=""; for p in $(APT_PKGS); do dpkg -s $$p >/dev/null 2>&1 || missing="$$missing $$p"; done; \
	$(PYTHON) -c 'import ensurepip, venv' 2>/dev/null || missing="$$missing python3-venv"; \
	if [ -n "$$missing" ]; then \
	  echo "installing system packages:$$missing"; \
	  SUDO=""; [ "$$(id -u)" = 0 ] || SUDO=sudo; \
	  LOCK="-o DPkg::Lock::Timeout=600"; \
	  $$SUDO apt-get $$LOCK update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get $$LOCK install -y -qq $$missing; \
	fi

venv: $(VENV)/.installed

$(VENV)/.installed: pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	$(PY) -m pip install -q -e '.[dev,plot]'
	touch $@

firmware: sysdeps
	cmake -S firmware/host -B $(BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
	cmake --build $(BUILD) -j2

# what make run runs, alone: robot-sim (the unit tests and the sanitized build are make test's)
robot-sim: sysdeps
	cmake -S firmware/host -B $(BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
	cmake --build $(BUILD) -j2 --target robot-sim

run: sysdeps venv robot-sim
	$(PY) -m pathbot.cli sim $(MAP) --robot-sim $(ROBOT_SIM)

ctest: firmware
	ctest --test-dir $(BUILD) --output-on-failure

# Compile the firmware against an ESP-IDF tree: IDF_PATH, or make firmware-check IDF=/path.
# Without one it prints "firmware-check: skipped (no ESP-IDF: set IDF_PATH)", as in CI.
IDF ?= $(IDF_PATH)
firmware-check:
	@rc=0; IDF_PATH="$(IDF)" tools/firmware_check.sh || rc=$$?; \
	if [ $$rc != 0 ] && [ $$rc != 3 ]; then exit $$rc; fi

pytest: venv
	ROBOT_SIM=$(abspath $(ROBOT_SIM)) SDL_VIDEODRIVER=dummy SDL_AUDIODRIVER=dummy $(PY) -m pytest -q

lint: venv
	$(VENV)/bin/ruff check src tests tools benchmarks

test: setup
	$(MAKE) --no-print-directory ctest
	$(MAKE) --no-print-directory firmware-check
	$(MAKE) --no-print-directory lint
	$(MAKE) --no-print-directory pytest

# The quick loop while editing: ctest, lint and the tests not marked slow (tests/conftest.py).
test-fast: setup
	$(MAKE) --no-print-directory ctest
	$(MAKE) --no-print-directory lint
	ROBOT_SIM=$(abspath $(ROBOT_SIM)) SDL_VIDEODRIVER=dummy SDL_AUDIODRIVER=dummy $(PY) -m pytest -q -m "not slow"

bench: setup
	$(PY) -m pip install -q -e '.[dev,plot,bench]'
	$(PY) benchmarks/run_all.py --build $(BUILD)

fuzz: setup
	@command -v clang++ >/dev/null || (apt-get update -qq && apt-get install -y -qq clang)
	mkdir -p build/fuzz/corpus
	cmake -S firmware/host -B build/fuzz -DCMAKE_CXX_COMPILER=clang++ -DROBOT_FUZZ=ON >/dev/null
	cmake --build build/fuzz --target fuzz_protocol fuzz_lidar -j2
	build/fuzz/fuzz_protocol -max_total_time=$(FUZZ_SECONDS) -max_len=2048 build/fuzz/corpus firmware/test/fuzz/seeds
	mkdir -p build/fuzz/corpus_lidar
	build/fuzz/fuzz_lidar -max_total_time=$(FUZZ_SECONDS) -max_len=8192 build/fuzz/corpus_lidar firmware/test/fuzz/seeds_lidar
	PATHBOT_FUZZ_RANDOM=1 PATHBOT_FUZZ_EXAMPLES=$(FUZZ_EXAMPLES) $(PY) -m pytest -q -p no:cacheprovider --timeout=0 \
		tests/test_hostile_logs.py tests/test_hostile_maps.py -k any_  # the log and map readers, hypothesis run long

clean:
	rm -rf build $(VENV) .pytest_cache .hypothesis
