# dexgrasp: `make demo` and `make test` set everything up themselves (Python 3.11 + pip).
PYTHON ?= python3
VENV   ?= .venv
PY     := $(VENV)/bin/python
DEX    := $(VENV)/bin/dexgrasp
STAMP  := $(VENV)/.installed-stamp
OUT    ?= out/demo
WORKERS ?= 2

.PHONY: demo daily daily-opposed opposed robustness test test-all bench bench-grasp bench-objects lint clean setup

setup: $(STAMP)

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --disable-pip-version-check -e '.[dev]'
	@touch $(STAMP)

demo: $(STAMP)
	@mkdir -p $(OUT)
	$(DEX) hand info | tee $(OUT)/hand_info.txt
	$(DEX) hand rom | tee $(OUT)/rom.txt
	$(DEX) hand linkages --plot $(OUT)/linkages.png | tee $(OUT)/linkages.txt
	$(DEX) hand kapandji | tee $(OUT)/kapandji.txt
	$(DEX) hand workspace --samples 20000 --seed 0 -o $(OUT)/workspace > $(OUT)/workspace.txt
	$(DEX) hand render --view iso -o $(OUT)/open_hand.png
	$(DEX) hand export --format urdf -o $(OUT)/urdf
	@for e in feix_taxonomy fingertip_force finger_passive_load hand_payload; do \
	  rm -rf $(OUT)/runs/$$e; \
	  $(DEX) run experiment experiments/$$e.yaml --out $(OUT)/runs/$$e --workers $(WORKERS) \
	    || exit $$?; \
	done
	@echo "demo outputs written to $(OUT)/: hand figures (*.txt, *.png, workspace/, urdf/)"
	@echo "experiment reports: $(OUT)/runs/*/report.html (and report.md)"
	@echo "the 33 Feix grasps (paper Fig. 7a): $(OUT)/runs/feix_taxonomy/report.html"
	@echo "more: make daily (the everyday objects, ~50 min on 2 cores), make daily-opposed (them on"
	@echo "the opposed-thumb variant), make opposed (the 33 on the opposed-thumb variant, ~18 min,"
	@echo "compared with the demo's run), make bench (speed figures)"

daily: $(STAMP)
	rm -rf $(OUT)/runs/daily_objects
	$(DEX) run experiment experiments/daily_objects.yaml --out $(OUT)/runs/daily_objects \
	  --workers $(WORKERS)

daily-opposed: $(STAMP)
	rm -rf $(OUT)/runs/daily_opposed_thumb
	$(DEX) run experiment experiments/daily_opposed_thumb.yaml \
	  --out $(OUT)/runs/daily_opposed_thumb --workers $(WORKERS)

opposed: $(STAMP)
	rm -rf $(OUT)/runs/feix_opposed_thumb
	$(DEX) run experiment experiments/feix_opposed_thumb.yaml --out $(OUT)/runs/feix_opposed_thumb \
	  --workers $(WORKERS)
	@if [ -d $(OUT)/runs/feix_taxonomy ]; then \
	  $(DEX) compare $(OUT)/runs/feix_taxonomy $(OUT)/runs/feix_opposed_thumb --only-changes \
	    | tee $(OUT)/opposed_vs_builtin.txt; fi

robustness: $(STAMP)
	@for e in feix_robustness feix_robustness_opposed_thumb; do \
	  rm -rf $(OUT)/runs/$$e; \
	  $(DEX) run experiment experiments/$$e.yaml --out $(OUT)/runs/$$e --workers $(WORKERS) \
	    || exit $$?; \
	done
	@echo "palm-noise robustness: $(OUT)/runs/feix_robustness*/report.html (summary: robustness)"

test: $(STAMP)
	$(PY) -m pytest -n $(WORKERS) -q

test-all: $(STAMP)
	$(PY) -m pytest -n $(WORKERS) -q -m ""

bench: $(STAMP)
	$(PY) benchmarks/bench_kinematics.py

bench-grasp: $(STAMP)
	$(PY) benchmarks/bench_grasp.py --physics-files 11 --profile-files 4

bench-objects: $(STAMP)
	$(PY) benchmarks/bench_decomposition.py

lint: $(STAMP)
	$(VENV)/bin/ruff check dexgrasp tests benchmarks

clean:
	rm -rf $(VENV) out .pytest_cache .hypothesis
