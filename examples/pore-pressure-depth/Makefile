# Pore pressure versus depth: the largest excess pore pressure over the
# passage of the paper5 train at 70 km/h, under the centre line, from the
# surface to 30 m, for the permeable and the impermeable ground surface (the
# paper's Figure 6(a)). README.md says what it shows and what to change.
#
#   make               full resolution into out/ (about 1 min on two cores)
#   make QUICK=1       low resolution into out-quick/ (a few seconds)
HERE := $(abspath $(dir $(lastword $(MAKEFILE_LIST))))
ONE_CASE := 1
include $(HERE)/../common.mk
TRAIN ?= paper5
PAD ?= 4

all: $(OUT)/depth.png $(OUT)/maxima.txt
	@echo "Pore pressure versus depth$(if $(Q), (QUICK=1: low resolution)): train=$(TRAIN), $(OUT)/"
	@awk '!/^#/ { printf "  %-16s largest %6.3f kPa at z = %4g m; %6.3f kPa at the surface, %6.3f kPa at z = %g m\n", $$1, $$2 / 1000, $$3, $$4 / 1000, $$5 / 1000, $$6 }' $(OUT)/maxima.txt
	@awk '$$1 == "permeable" { p = $$2 } $$1 == "impermeable" { i = $$2 } END { printf "  impermeable / permeable largest values: %.2f\n", i / p }' $(OUT)/maxima.txt
	@echo "  picture: $(OUT)/depth.png"

# pvifft warns that the pore pressure deep under the sealed surface has not
# decayed at the window's edges: consolidation, slower than the passage (README.md)
$(OUT)/history.pv: $(OUT)/coupled.pv
	$(BIN)/pvload train=$(TRAIN) $< | $(BIN)/pvifft components=pf pad=$(PAD) > $@.tmp
	mv $@.tmp $@

# the largest |p_f| over the passage at each depth under the centre line, a
# column per case (the row z = -0.5 m is the embankment top, where p_f = 0)
$(OUT)/depth.txt: $(OUT)/history.pv
	$(BIN)/pvstat measure=depth component=pf format=text $< > $@.tmp
	mv $@.tmp $@

# Per case: the largest value and its depth, the value at the surface and at
# the deepest receiver (Pa, m)
$(OUT)/maxima.txt: $(OUT)/depth.txt
	awk '/^# z/ { for (j = 2; j <= NF - 1; j++) { h[j] = $$(j + 1); sub(/\[.*/, "", h[j]) } nc = NF - 1; next } /^#/ || !NF || $$1 < 0 { next } \
	    { for (j = 2; j <= nc; j++) { if ($$j > m[j]) { m[j] = $$j; zm[j] = $$1 } if ($$1 == 0) s[j] = $$j; if ($$1 >= zd) d[j] = $$j } if ($$1 >= zd) zd = $$1 } \
	    END { print "# case max_pf[Pa] z_max[m] pf_surface[Pa] pf_deepest[Pa] z_deepest[m]"; \
	        for (j = 2; j <= nc; j++) printf "%s %.6g %g %.6g %.6g %g\n", h[j], m[j], zm[j], s[j], d[j], zd }' $< > $@.tmp
	mv $@.tmp $@

$(OUT)/depth.png: $(OUT)/depth.txt $(HERE)/depth.gp
	gnuplot -e "out='$@.tmp'; dir='$(OUT)'; train='$(TRAIN)'; \
	    title='$(if $(Q),QUICK=1: low resolution (quick.par),full resolution (kernel.par))'" $(HERE)/depth.gp
	mv $@.tmp $@
