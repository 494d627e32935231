# A speed sweep and the critical speed: the paper5 train at several speeds
# (one pvkernel run each, the cases of sweep.study), the largest displacement and velocity of the
# ground surface under the centre line versus the speed (pvstat
# measure=sweep), and the speed of the largest displacement, the critical
# speed, against the ground's shear and Rayleigh wave speeds. README.md says
# what it shows and what to change.
#
#   make               13 speeds at full resolution into out/ (about 4 min on two cores)
#   make QUICK=1       3 speeds at low resolution into out-quick/ (a few seconds)
#   make SPEEDS='180 200 220' LW=480 EMB...   see the variables below
HERE := $(abspath $(dir $(lastword $(MAKEFILE_LIST))))
include $(HERE)/../common.mk
# train speeds [km/h], each its own pvkernel run
SPEEDS ?= $(call pick,100 140 170 180 190 195 200 205 210 220 240 260 300,170 200 240)
# the window in metres of track: T = LW / V at every speed
LW ?= 240
TRAIN ?= paper5
PAD ?= 8

all: $(OUT)/sweep.png $(OUT)/crit.txt
	@echo "Speed sweep$(if $(Q), (QUICK=1: low resolution)): train=$(TRAIN), speeds $(SPEEDS) km/h, $(OUT)/"
	@awk '$$1 == "Vs" || $$1 == "cR_undrained" { printf "  %-13s %6.1f km/h\n", $$1, $$3 }' $(OUT)/waves.txt
	@awk '!/^#/ && $$4 != "none" { printf "  %-9s |%s| %-12s at %6.1f km/h = %.3f V_s = %.3f c_R: %.4g %s%s\n", $$3, $$1, $$2, $$5, $$6, $$7, $$8, $$1 == "uz" ? "mm" : "mm/s", $$9 == "end" ? " (at the end of the sweep)" : "" }' $(OUT)/crit.txt
	@echo "  picture: $(OUT)/sweep.png"

comma := ,
empty :=
space := $(empty) $(empty)
# the study's axes and parameters from make's variables (pvstudy override=)
OVERRIDE = speed=$(subst $(space),$(comma),$(strip $(SPEEDS)))km/h;LW=$(LW);train=$(TRAIN);pad=$(PAD)$(if $(Q),;kernel=par=$(HERE)/kernel.par par=$(HERE)/quick.par)

# every speed a case of sweep.study, run on every core and kept in
# $(OUT)/study/cases/ (a new speed is one new case; the others are not run again)
$(OUT)/study/table.csv: $(HERE)/sweep.study $(HERE)/kernel.par $(HERE)/couple.par $(if $(Q),$(HERE)/quick.par) FORCE
	@mkdir -p $(@D)
	$(BIN)/pvstudy run $(HERE)/sweep.study out=$(OUT)/study override='$(OVERRIDE)' > $(OUT)/study/run.txt
	$(BIN)/pvstudy collect $(HERE)/sweep.study out=$(OUT)/study override='$(OVERRIDE)' > /dev/null
FORCE:

# the largest |u_z| and |v_z| at the ground surface under the centre line,
# one row per speed (as pvstat measure=sweep prints them)
$(OUT)/sweep-%.txt: $(OUT)/study/table.csv
	awk -F, -v c=$* 'NR == 1 { for (j = 1; j <= NF; j++) col[$$j] = j; next } \
	    { printf "%s %s %s\n", $$col["speed"], $$col[c "_permeable"], $$col[c "_impermeable"] }' $< | sort -g | \
	    { printf '# pvstudy %s; units: m%s\n# speed[m/s] permeable[m%s] impermeable[m%s]\n' sweep.study \
	        "$(if $(filter vz,$*),/s)" "$(if $(filter vz,$*),/s)" "$(if $(filter vz,$*),/s)"; cat; } > $@.tmp
	mv $@.tmp $@

$(OUT)/waves.txt: $(HERE)/kernel.par
	@mkdir -p $(@D)
	$(call waves_cmd,par=$(HERE)/kernel.par) > $@.tmp
	mv $@.tmp $@

# For each component and case, two rows: the largest value ("largest") and
# the first local maximum along the sweep ("first-max", as docs/PAPER.md takes
# Figure 4's critical speed; none when the values only grow). Each speed is
# refined by the parabola through that sample and its two neighbours (when it
# is not the first or last speed): m/s, km/h, V/V_s, V/c_R (undrained), the
# value (mm, mm/s), and "end" when it is the first or last speed.
$(OUT)/crit.txt: $(OUT)/sweep-uz.txt $(OUT)/sweep-vz.txt $(OUT)/waves.txt
	vs=$$(awk '$$1 == "Vs" { print $$2 }' $(OUT)/waves.txt); \
	cr=$$(awk '$$1 == "cR_undrained" { print $$2 }' $(OUT)/waves.txt); \
	echo "# component case kind speed[m/s] speed[km/h] V/Vs V/cR value[mm|mm/s] where (Vs = $$vs m/s, cR = $$cr m/s)" > $@.tmp; \
	for c in uz vz; do awk -v c=$$c -v vs=$$vs -v cr=$$cr \
	    'function out(kind, k, j,   vc, ym, x0, x1, x2, y0, y1, y2, d, A, B, C) { vc = v[k]; ym = y[k, j]; \
	        if (k > 1 && k < n) { x0 = v[k-1]; x1 = v[k]; x2 = v[k+1]; y0 = y[k-1, j]; y1 = y[k, j]; y2 = y[k+1, j]; \
	            d = (x0 - x1) * (x0 - x2) * (x1 - x2); A = (x2 * (y1 - y0) + x1 * (y0 - y2) + x0 * (y2 - y1)) / d; \
	            B = (x2 * x2 * (y0 - y1) + x1 * x1 * (y2 - y0) + x0 * x0 * (y1 - y2)) / d; C = y1 - A * x1 * x1 - B * x1; \
	            if (A < 0) { vc = -B / (2 * A); ym = A * vc * vc + B * vc + C } } \
	        printf "%s %s %s %.5g %.5g %.4f %.4f %.5g %s\n", c, h[j], kind, vc, vc * 3.6, vc / vs, vc / cr, 1000 * ym, \
	            (k == 1 || k == n) ? "end" : "inside" } \
	    /^# speed/ { for (j = 2; j <= NF - 1; j++) { h[j] = $$(j + 1); sub(/\[.*/, "", h[j]) } nc = NF - 1; next } /^#/ || !NF { next } \
	    { n++; v[n] = $$1; for (j = 2; j <= nc; j++) y[n, j] = $$j } \
	    END { for (j = 2; j <= nc; j++) { k = 1; for (i = 2; i <= n; i++) if (y[i, j] > y[k, j]) k = i; out("largest", k, j); \
	        k = 0; for (i = n - 1; i >= 2; i--) if (y[i, j] > y[i - 1, j] && y[i, j] >= y[i + 1, j]) k = i; \
	        if (k) out("first-max", k, j); else printf "%s %s first-max none\n", c, h[j] } }' $(OUT)/sweep-$$c.txt; done >> $@.tmp
	mv $@.tmp $@

$(OUT)/sweep.png: $(OUT)/sweep-uz.txt $(OUT)/sweep-vz.txt $(OUT)/crit.txt $(OUT)/waves.txt $(HERE)/sweep.gp
	gnuplot -e "out='$@.tmp'; dir='$(OUT)'; train='$(TRAIN)'; \
	    title='$(if $(Q),QUICK=1: low resolution (quick.par),full resolution (kernel.par))'" $(HERE)/sweep.gp
	mv $@.tmp $@
