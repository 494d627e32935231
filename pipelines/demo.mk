# `make demo`: the paper's Figure 5 case from scratch. A train of five
# high-speed cars at 250 km/h (constant axle loads) on the Table 2 track, the
# Table 3 embankment and the Table 4 saturated ground (b = 1e6 N s/m^4), for
# the permeable and the impermeable ground surface: the vertical velocity at
# the ground surface under the centre line, as a time history and a spectrum.
# The embankment is read as docs/PAPER.md reads it (EMB=paper-stiff: mu_e =
# 54 MPa, the only reading with the critical speed above Vs that the paper
# states); EMB=paper takes Table 3's 5.4 MPa as printed.
# Every target is written to a temporary name and renamed when complete; a
# pipeline fails when any of its commands does (.DELETE_ON_ERROR, pipefail).
BIN ?= bin
OUT ?= out/demo
SPEED ?= 250km/h
# the resolution follows from TOL (docs/ACCURACY.md: 16 modes at 5e-3);
# MODES=32 overrides the modes
TOL ?= 5e-3
MODES ?=
THREADS ?= 2
EMB ?= paper-stiff
SHELL := /bin/bash
.SHELLFLAGS := -o pipefail -ec
.DELETE_ON_ERROR:
.PHONY: all

CASES := permeable impermeable

all: $(OUT)/fig5.png $(OUT)/peaks.txt
	@echo "Figure 5 case: $(SPEED), constant axle loads, ground surface y = 0, z = 0,"
	@echo "  embankment=$(EMB) ($(if $(filter paper-stiff,$(EMB)),mu_e = 54 MPa: the reading docs/PAPER.md uses,mu_e = 5.4 MPa as Table 3 prints it; docs/PAPER.md uses EMB=paper-stiff))"
	@awk '/^vz y0:z0/ { printf "  peak vertical velocity, %-11s surface: %6.1f mm/s at t = %+.3f s (estimated error %.2g %%)\n", $$5, 1000 * $$7, $$8, 100 * $$12 }' $(OUT)/peaks.txt
	@echo "  picture: $(OUT)/fig5.png   streams and tables: $(OUT)/"

$(OUT)/ground.pv:
	@mkdir -p $(OUT)
	$(BIN)/pvkernel speed=$(SPEED) tol=$(TOL) $(if $(MODES),modes=$(MODES)) y=0 \
	    hydraulic=permeable,impermeable threads=$(THREADS) > $@.tmp
	mv $@.tmp $@

$(OUT)/coupled.pv: $(OUT)/ground.pv
	$(BIN)/pvcouple embankment=$(EMB) $< > $@.tmp
	mv $@.tmp $@

$(OUT)/loaded.pv: $(OUT)/coupled.pv
	$(BIN)/pvload train=paper5 $< > $@.tmp
	mv $@.tmp $@

$(OUT)/history.pv: $(OUT)/loaded.pv
	$(BIN)/pvifft components=vz kind=both $< > $@.tmp
	mv $@.tmp $@

$(OUT)/peaks.txt: $(OUT)/history.pv
	$(BIN)/pvcat frames=0 $< | $(BIN)/pvstat measure=summary format=text > $@.tmp
	mv $@.tmp $@

$(OUT)/vz-%.txt: $(OUT)/history.pv
	$(BIN)/pvdump frames=0 select=component:vz,receiver:y0:z0,hydraulic:$* $< > $@.tmp
	mv $@.tmp $@

$(OUT)/spec-%.txt: $(OUT)/history.pv
	$(BIN)/pvdump frames=1 polar=y select=component:vz,receiver:y0:z0,hydraulic:$* $< > $@.tmp
	mv $@.tmp $@

$(OUT)/fig5.png: $(CASES:%=$(OUT)/vz-%.txt) $(CASES:%=$(OUT)/spec-%.txt) pipelines/fig5.gp
	gnuplot -e "out='$@.tmp'; dir='$(OUT)'; speed='$(SPEED)'; emb='$(EMB)'" pipelines/fig5.gp
	mv $@.tmp $@
