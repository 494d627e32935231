# `make leaky` (or `make -f pipelines/leaky.mk`): the leaky surface between
# the paper's two hydraulic limits (docs/THEORY.md, "The leaky surface").
# The Figure 5 case (paper soil, paper5 train, embankment paper-stiff,
# constant axle loads) at each speed: the peak vertical velocity at the
# ground surface and the peak pore pressure 1 m and 2 m under the centre
# line, for a surface conductance chi over six decades, beside the
# permeable (chi -> infinity) and the impermeable (chi = 0) surfaces. One
# table per speed, out/leaky/leaky-<speed>.txt, and out/leaky/leaky.png.
# Every target is written to a temporary name and renamed when complete.
BIN ?= bin
OUT ?= out/leaky
SPEEDS ?= 70 250
CHIS ?= 1e-10 1e-9 1e-8 1e-7 1e-6 1e-5 1e-4
TOL ?= 5e-3
SHELL := /bin/bash
.SHELLFLAGS := -o pipefail -ec
.DELETE_ON_ERROR:
.PHONY: all
.SECONDARY:

both := permeable,impermeable
chain = $(BIN)/pvkernel speed=$(1)km/h tol=$(TOL) y=0 z=1,2 $(2) | $(BIN)/pvcouple embankment=paper-stiff | \
    $(BIN)/pvload train=paper5 | $(BIN)/pvifft components=vz,pf warn=n | $(BIN)/pvstat measure=summary format=text
# the peaks of one run as "vz pf(1 m) pf(2 m)" per hydraulic case H
peaks = awk -v h=$(1) '$$5 == h && $$1 == "vz" && $$2 == "y0:z0" { v = $$7 } $$5 == h && $$1 == "pf" && $$2 == "y0:z1" { p1 = $$7 } \
    $$5 == h && $$1 == "pf" && $$2 == "y0:z2" { p2 = $$7 } END { printf "%.10g %.10g %.10g", v, p1, p2 }'

all: $(OUT)/leaky.png
	@for v in $(SPEEDS); do echo "== $$v km/h"; cat $(OUT)/leaky-$$v.txt; done
	@echo "picture: $(OUT)/leaky.png"

$(OUT)/%/limits.txt:
	@mkdir -p $(@D)
	$(call chain,$*,hydraulic=$(both)) > $@.tmp
	mv $@.tmp $@

$(OUT)/%/chi.txt:
	@mkdir -p $(@D)
	for c in $(CHIS); do \
	    printf '%s ' $$c; $(call chain,$*,hydraulic=leaky chi=$$c) | $(call peaks,leaky); echo; \
	done > $@.tmp
	mv $@.tmp $@

$(OUT)/leaky-%.txt: $(OUT)/%/limits.txt $(OUT)/%/chi.txt
	{ echo "# the Figure 5 case at $* km/h: peaks against the surface conductance chi [m/(Pa s)]"; \
	  echo "# chi  vz(y=0, z=0)[m/s]  pf(z=1 m)[Pa]  pf(z=2 m)[Pa]  (inf: permeable, 0: impermeable)"; \
	  printf 'inf '; $(call peaks,permeable) < $(OUT)/$*/limits.txt; echo; \
	  cat $(OUT)/$*/chi.txt; \
	  printf '0 '; $(call peaks,impermeable) < $(OUT)/$*/limits.txt; echo; } > $@.tmp
	mv $@.tmp $@

$(OUT)/leaky.png: $(SPEEDS:%=$(OUT)/leaky-%.txt) pipelines/leaky.gp
	gnuplot -e "out='$@.tmp'; dir='$(OUT)'; speeds='$(SPEEDS)'" pipelines/leaky.gp
	mv $@.tmp $@
