# `make paper` (or `make -f pipelines/paper.mk`): every result of the paper's
# Section 3 (Figures 3(a) and 4-17), each as data tables and a gnuplot PNG
# under $(OUT)/<figure>/. docs/PAPER.md says what each figure shows, how it
# compares with the paper and why it differs where it does.
#
#   make paper                       everything (see docs/PAPER.md for the runtime)
#   make -j2 paper                   the same on two cores
#   make -f pipelines/paper.mk fig4  one figure (fig3 fig4 fig4-density fig5 ... fig17 sleeper)
#   make -f pipelines/paper.mk paper-quick   a smoke test at low resolution, out/paper-quick/
#
# Variables can be set on the command line (`make paper MODES=32`).
#
# The streams of each case live under $(OUT)/streams/<case>/, where the case
# is SOIL_SPEED_F0_GRID (speed in km/h, f0 in Hz, GRID one of the grids
# below): for each embankment reading E and sleeper form S,
# E.S.coupled.pv (pvkernel piped into pvcouple: the ground streams are not
# kept, they would be 90 % of the disk), then E.S.history.pv and
# E.S.spectrum.pv (pvload piped into pvifft). Figures that need the same
# case share its streams. Every target is written to a temporary name and
# renamed when complete; a pipeline fails when any of its commands does
# (.DELETE_ON_ERROR, pipefail). The streams are kept (.PRECIOUS).
BIN ?= bin
OUT ?= out/paper
S ?= $(OUT)/streams
THREADS ?= 2
# Transverse modes: with the mortar sleeper form 16 modes put the peak
# velocity at the ground surface within 0.2% of 32 modes (docs/PAPER.md).
MODES ?= 16
# Sleeper form and embankment reading, always passed explicitly (never
# pvcouple's defaults). EMB is used for Figures 3 and 5-17; Figure 4 shows
# both readings (paper: mu_e = 5.4 MPa as printed; paper-stiff: 54 MPa).
SLEEPER ?= mortar
EMB ?= paper-stiff
TRAIN ?= paper5
# q grids, in space: a window of LW metres of track (T = LW / V) with NQ
# samples, so dq = 2 pi / LW and |q| < pi NQ / LW whatever the speed.
#  w, wd: surface velocities and harmonic loads: LW1 = 240 m (a 119 m train
#         and its decay), |q| < 10 1/m (peaks converged to 0.3%; the Doppler
#         band of a 40 Hz load at 70 km/h reaches q = 7.1 1/m)
#  sd:    pore pressure versus depth under constant loads: the quasi-static
#         field at 30 m depth spreads over the whole train, LW2 = 960 m
#  s1:    Figure 3(a), displacements (slowly decaying): the LW2 grid
LW1 ?= 240
NQ1 ?= 768
LW2 ?= 960
NQ2 ?= 1024
DEPTHS ?= 0.1,0.2,0.3,0.5,0.75,1,1.5,2,2.5,3,3.5,4,5,6,7,8,10,12,14,17,20,25,30
SPEEDS ?= 50 70 100 130 150 170 180 190 200 210 220 230 240 250 270 300 350 400
SPEEDS_G ?= 170 190 200 210 220 230 240 250 260 270 300
F0S ?= 0 2.5 5 7.5 10 12.5 15 20 25 30 35 40
PAD ?= 8
SHELL := /bin/bash
.SHELLFLAGS := -o pipefail -ec
.DELETE_ON_ERROR:
.PRECIOUS: $(S)/%.history.pv $(S)/%.spectrum.pv \
    $(foreach e,paper paper-stiff,$(foreach s,weak literal mortar $(SLEEPER),$(S)/%/$(e).$(s).coupled.pv))
.SECONDEXPANSION:

FIGS := fig3 fig4 fig4-density fig5 fig6 fig7 fig8 fig9 fig10 fig11 fig12 fig13 fig14 fig15 fig16 fig17 sleeper
HYDS := permeable impermeable impermeable-dpdz
V := $(EMB).$(SLEEPER)
.PHONY: paper paper-quick all $(FIGS)

paper all: $(foreach f,$(FIGS),$(OUT)/$(f)/$(f).png) $(OUT)/summary.txt
	@echo "Section 3 of the paper: $(words $(FIGS)) figures under $(OUT)/ (docs/PAPER.md); key numbers:"
	@cat $(OUT)/summary.txt

$(foreach f,$(FIGS),$(eval $(f): $(OUT)/$(f)/$(f).png))

paper-quick:
	@$(MAKE) --no-print-directory -f pipelines/paper.mk OUT=out/paper-quick MODES=8 \
	    NQ1=128 NQ2=256 PAD=4 DEPTHS=0.5,1,2,2.5,3,5,10,20,30 \
	    'SPEEDS=70 150 200 250 300' 'SPEEDS_G=200 230 260' 'F0S=0 10 20 30 40' paper

# ---------------------------------------------------------------- streams
# The case stem SOIL_SPEED_F0_GRID, word by word.
cw = $(word $(1),$(subst _, ,$(firstword $(subst /, ,$(2)))))
nq_w := $(NQ1)
nq_wd := $(NQ1)
nq_sd := $(NQ2)
nq_s1 := $(NQ2)
lw_w := $(LW1)
lw_wd := $(LW1)
lw_sd := $(LW2)
lw_s1 := $(LW2)
rec_w := y=0 hydraulic=all
rec_wd := y=0 z=$(DEPTHS) hydraulic=all
rec_sd := y=0 z=$(DEPTHS) hydraulic=all
rec_s1 := y=0 hydraulic=permeable
comp_w := vz,pf
comp_wd := vz,pf
comp_sd := vz,pf
comp_s1 := uz,vz
# soil words: the pvkernel presets, and paper-grains for Table 4's density read
# as the grains' (rho = n rho_f + (1 - n) 1816 = 1489.6 kg/m^3)
soilargs = $(if $(filter paper-grains,$(1)),soil=paper rho_reading=grains,soil=$(1))
window = $(shell awk 'BEGIN { printf "%.12g", $(lw_$(1)) / ($(2) / 3.6) }')

# pvkernel piped into pvcouple, for each embankment reading and sleeper form
kernel = $(BIN)/pvkernel $(call soilargs,$(call cw,1,$(1))) speed=$(call cw,2,$(1))km/h f0=$(call cw,3,$(1)) \
    window=$(call window,$(call cw,4,$(1)),$(call cw,2,$(1))) nq=$(nq_$(call cw,4,$(1))) \
    $(rec_$(call cw,4,$(1))) modes=$(MODES) threads=$(THREADS)
define couple_rule
$(S)/%/$(1).$(2).coupled.pv:
	@mkdir -p $$(@D)
	$$(call kernel,$$*) | $(BIN)/pvcouple embankment=$(1) sleeper=$(2) threads=$(THREADS) > $$@.tmp
	mv $$@.tmp $$@
endef
$(foreach e,paper paper-stiff,$(foreach s,$(sort weak literal mortar $(SLEEPER)),\
    $(eval $(call couple_rule,$(e),$(s)))))

# pvload piped into pvifft
$(S)/%.history.pv: $(S)/%.coupled.pv
	$(BIN)/pvload train=$(TRAIN) $< | \
	    $(BIN)/pvifft components=$(comp_$(call cw,4,$*)) kind=history align=train pad=$(PAD) > $@.tmp
	mv $@.tmp $@

$(S)/%.spectrum.pv: $(S)/%.coupled.pv
	$(BIN)/pvload train=$(TRAIN) $< | $(BIN)/pvifft components=$(comp_$(call cw,4,$*)) kind=spectrum > $@.tmp
	mv $@.tmp $@

# The case of a surface-velocity result: harmonic loads at 10 and 30 Hz share
# the runs with depth receivers (Figures 10, 11, 14, 15).
vcase = $(1)_$(2)_$(3)_$(if $(filter 10 30,$(3)),wd,w)
hist = $(S)/$(1)/$(if $(2),$(2),$(V)).history.pv
spec = $(S)/$(1)/$(if $(2),$(2),$(V)).spectrum.pv

# ---------------------------------------------------------------- Figure 3(a)
# Embankment top (centre line) vertical displacement at 70 km/h, elastic
# ground: the paper's fluidless limit and the single-phase soil, both
# embankment readings.
define fig3_rule
$(OUT)/fig3/uz-$(1)-$(2).txt: $(call hist,paper-$(1)_70_0_s1,$(2).$(SLEEPER))
	@mkdir -p $$(@D)
	$(BIN)/pvdump select=component:uz,receiver:top,hydraulic:permeable $$< > $$@.tmp
	mv $$@.tmp $$@
endef
$(foreach s,fluidless elastic,$(foreach e,paper paper-stiff,$(eval $(call fig3_rule,$(s),$(e)))))
F3 := $(foreach s,fluidless elastic,$(foreach e,paper paper-stiff,$(OUT)/fig3/uz-$(s)-$(e).txt))

$(OUT)/fig3/peaks.txt: $(foreach s,fluidless elastic,$(foreach e,paper paper-stiff,$(call hist,paper-$(s)_70_0_s1,$(e).$(SLEEPER))))
	@mkdir -p $(@D)
	for f in $^; do $(BIN)/pvstat measure=peak component=uz format=text $$f | \
	    awk -v f=$$f '/^#/ { next } $$2 == "top" { print f, $$0 }'; done > $@.tmp
	mv $@.tmp $@

$(OUT)/fig3/fig3.png: $(F3) $(OUT)/fig3/peaks.txt pipelines/fig3.gp
	gnuplot -e "out='$@.tmp'; dir='$(@D)'; emb='$(EMB)'" pipelines/fig3.gp
	mv $@.tmp $@

# ---------------------------------------------------------------- Figure 4
# Maximum vertical velocity at the ground surface (y = 0, z = 0) versus the
# train speed, constant axle loads, both embankment readings.
F4H = $(foreach v,$(2),$(call hist,$(3)_$(v)_0_w,$(1).$(SLEEPER)))
$(OUT)/fig4/sweep-%.txt: $$(call F4H,$$*,$$(SPEEDS),paper)
	@mkdir -p $(@D)
	$(BIN)/pvstat measure=sweep sweep=speed component=vz receiver=y0:z0 format=text $^ > $@.tmp
	mv $@.tmp $@

# The same with Table 4's density read as the grains' (rho = 1489.6 kg/m^3,
# Vs = 63.5 m/s instead of 57.5 m/s), around the critical speeds.
$(OUT)/fig4-density/sweep-%.txt: $$(call F4H,$$*,$$(SPEEDS_G),paper-grains)
	@mkdir -p $(@D)
	$(BIN)/pvstat measure=sweep sweep=speed component=vz receiver=y0:z0 format=text $^ > $@.tmp
	mv $@.tmp $@

# The ground's wave speeds from the soil preset (a two-q pvkernel run gives
# its metadata): Vs = sqrt(mu / rho) and the Rayleigh speed for the drained
# and for the undrained Poisson's ratio (lambda_u = lambda + alpha^2 M: at
# these frequencies the pore fluid moves with the skeleton).
$(OUT)/waves-%.txt:
	@mkdir -p $(@D)
	$(BIN)/pvkernel $(call soilargs,$*) speed=100km/h nq=2 modes=1 hydraulic=permeable threads=1 | $(BIN)/pvinfo stats=n | \
	awk -F= '/meta: soil\./ { sub(/.*meta: soil\./, "", $$1); s[$$1] = $$2 } \
	    function rayleigh(nu,   k2, lo, hi, x, f, i) { k2 = (1 - 2 * nu) / (2 * (1 - nu)); lo = 0.5; hi = 0.999999; \
	        for (i = 0; i < 100; i++) { x = (lo + hi) / 2; f = (2 - x * x) ^ 2 - 4 * sqrt(1 - x * x) * sqrt(1 - k2 * x * x); \
	            if (f > 0) hi = x; else lo = x } return x } \
	    END { mu = s["mu"]; rho = s["rho"]; la = s["lambda"]; lu = la + (s["elastic"] ? 0 : s["alpha"] ^ 2 * s["M"]); \
	        vs = sqrt(mu / rho); nd = la / (2 * (la + mu)); nu = lu / (2 * (lu + mu)); \
	        printf "# soil %s: mu = %g Pa, rho = %g kg/m^3; name speed[m/s] speed[km/h] (Poisson ratio, c/Vs)\n", "$*", mu, rho; \
	        printf "Vs %.6g %.6g\n", vs, vs * 3.6; \
	        printf "cR_drained %.6g %.6g nu %.4g ratio %.5f\n", rayleigh(nd) * vs, rayleigh(nd) * vs * 3.6, nd, rayleigh(nd); \
	        printf "cR_undrained %.6g %.6g nu %.4g ratio %.5f\n", rayleigh(nu) * vs, rayleigh(nu) * vs * 3.6, nu, rayleigh(nu); \
	        printf "paper_1.05Vs %.6g %.6g\n", 1.05 * vs, 1.05 * vs * 3.6 }' > $@.tmp
	mv $@.tmp $@

# The critical speed of each sweep column: the first local maximum of the
# velocity (at higher speeds it rises again, docs/PAPER.md), refined by the
# parabola through that sample and its two neighbours.
waves_fig4 := $(OUT)/waves-paper.txt
waves_fig4-density := $(OUT)/waves-paper-grains.txt
$(OUT)/%/crit.txt: $(OUT)/%/sweep-paper.txt $(OUT)/%/sweep-paper-stiff.txt $$(waves_$$*)
	vs=$$(awk '$$1 == "Vs" { print $$2 }' $(waves_$*)); \
	echo "# embankment hydraulic: speed of the first maximum of the velocity [m/s] [km/h] [/Vs], its value [m/s] (Vs = $$vs m/s)" > $@.tmp; \
	for e in paper paper-stiff; do awk -v e=$$e -v vs=$$vs \
	    '/^# speed/ { for (j = 2; j < NF; j++) { h[j] = $$(j + 1); sub(/\[.*/, "", h[j]) } nc = NF - 1; next } /^#/ || !NF { next } \
	    { n++; v[n] = $$1; for (j = 2; j <= nc; j++) y[n, j] = $$j } \
	    END { for (j = 2; j <= nc; j++) { k = n; for (i = n - 1; i >= 2; i--) if (y[i, j] > y[i - 1, j] && y[i, j] >= y[i + 1, j]) k = i; \
	        vc = v[k]; ym = y[k, j]; \
	        if (k > 1 && k < n) { x0 = v[k-1]; x1 = v[k]; x2 = v[k+1]; y0 = y[k-1, j]; y1 = y[k, j]; y2 = y[k+1, j]; \
	            d = (x0 - x1) * (x0 - x2) * (x1 - x2); A = (x2 * (y1 - y0) + x1 * (y0 - y2) + x0 * (y2 - y1)) / d; \
	            B = (x2 * x2 * (y0 - y1) + x1 * x1 * (y2 - y0) + x0 * x0 * (y1 - y2)) / d; C = y1 - A * x1 * x1 - B * x1; \
	            if (A < 0) { vc = -B / (2 * A); ym = A * vc * vc + B * vc + C } } \
	        printf "%s %s %.5g %.5g %.4f %.5g%s\n", e, h[j], vc, vc * 3.6, vc / vs, ym, \
	            (k == n ? " (no local maximum: the last speed)" : "") } }' $(OUT)/$*/sweep-$$e.txt; done >> $@.tmp
	mv $@.tmp $@

define fig4_rule
$(OUT)/$(1)/$(1).png: $(OUT)/$(1)/sweep-paper.txt $(OUT)/$(1)/sweep-paper-stiff.txt $(OUT)/$(1)/crit.txt $(waves_$(1)) $(OUT)/waves-paper.txt pipelines/fig4.gp
	gnuplot -e "out='$$@.tmp'; dir='$$(@D)'; waves='$(waves_$(1))'; refwaves='$(OUT)/waves-paper.txt'" pipelines/fig4.gp
	mv $$@.tmp $$@
endef
$(foreach f,fig4 fig4-density,$(eval $(call fig4_rule,$(f))))

# ---------------------------------------------------------------- velocity figures
# Vertical velocity at the ground surface under the centre line: history and
# receiver spectrum for the three hydraulic cases. FIG SOIL SPEED F0 TMIN TMAX FMAX
define velfig
$(OUT)/$(1)/vz-%.txt: $(call hist,$(call vcase,$(2),$(3),$(4)))
	@mkdir -p $$(@D)
	$(BIN)/pvdump select=component:vz,receiver:y0:z0,hydraulic:$$* $$< > $$@.tmp
	mv $$@.tmp $$@
$(OUT)/$(1)/spec-%.txt: $(call spec,$(call vcase,$(2),$(3),$(4)))
	@mkdir -p $$(@D)
	$(BIN)/pvdump polar=y select=component:vz,receiver:y0:z0,hydraulic:$$* $$< > $$@.tmp
	mv $$@.tmp $$@
$(OUT)/$(1)/peaks.txt: $(call hist,$(call vcase,$(2),$(3),$(4)))
	@mkdir -p $$(@D)
	$(BIN)/pvstat measure=summary component=vz format=text $$< > $$@.tmp
	mv $$@.tmp $$@
$(OUT)/$(1)/$(1).png: $(HYDS:%=$(OUT)/$(1)/vz-%.txt) $(HYDS:%=$(OUT)/$(1)/spec-%.txt) $(OUT)/$(1)/peaks.txt $(OUT)/waves-$(2).txt pipelines/vel.gp
	cr=$$$$(awk '$$$$1 == "cR_undrained" { print $$$$2 }' $(OUT)/waves-$(2).txt); \
	gnuplot -e "out='$$@.tmp'; dir='$$(@D)'; fig='$(1)'; soil='$(2)'; speed=$(3); f0=$(4); tmin=$(5); tmax=$(6); fmax=$(7); \
	    cr=$$$$cr; emb='$(EMB)'; sleeper='$(SLEEPER)'" pipelines/vel.gp
	mv $$@.tmp $$@
endef
$(eval $(call velfig,fig5,paper,250,0,-0.3,2.3,40))
$(eval $(call velfig,fig8,paper,70,10,-1,7.5,30))
$(eval $(call velfig,fig9,paper,250,10,-0.3,2.3,60))
$(eval $(call velfig,fig12,paper,70,30,-1,7.5,50))
$(eval $(call velfig,fig13,paper,250,30,-0.3,2.3,120))

# ---------------------------------------------------------------- pore pressure versus depth
# Maximum |pf| under the centre line versus depth at 70 and 250 km/h.
# FIG SOIL F0 (constant loads use the long sd grid, harmonic ones the wd runs)
dcase = $(1)_$(2)_$(3)_$(if $(filter 0,$(3)),sd,wd)
define depthfig
$(OUT)/$(1)/depth-%.txt: $$$$(call hist,$$$$(call dcase,$(2),$$$$*,$(3)))
	@mkdir -p $$(@D)
	$(BIN)/pvstat measure=depth component=pf format=text $$< > $$@.tmp
	mv $$@.tmp $$@
$(OUT)/$(1)/$(1).png: $(OUT)/$(1)/depth-70.txt $(OUT)/$(1)/depth-250.txt pipelines/depth.gp
	gnuplot -e "out='$$@.tmp'; dir='$$(@D)'; fig='$(1)'; soil='$(2)'; f0=$(3); emb='$(EMB)'; sleeper='$(SLEEPER)'" pipelines/depth.gp
	mv $$@.tmp $$@
endef
$(eval $(call depthfig,fig6,paper,0))
$(eval $(call depthfig,fig7,paper-lowperm,0))
$(eval $(call depthfig,fig10,paper,10))
$(eval $(call depthfig,fig11,paper-lowperm,10))
$(eval $(call depthfig,fig14,paper,30))
$(eval $(call depthfig,fig15,paper-lowperm,30))

# ---------------------------------------------------------------- velocity versus load frequency
# Maximum vertical velocity at the ground surface versus f0 at 70 and 250
# km/h, one run per f0 (f0 = 0: constant loads). FIG SOIL
define f0fig
$(OUT)/$(1)/sweep-%.txt: $$$$(foreach f,$$$$(F0S),$$$$(call hist,$$$$(call vcase,$(2),$$$$*,$$$$(f))))
	@mkdir -p $$(@D)
	$(BIN)/pvstat measure=sweep sweep=f0 component=vz receiver=y0:z0 format=text $$^ > $$@.tmp
	mv $$@.tmp $$@
$(OUT)/$(1)/$(1).png: $(OUT)/$(1)/sweep-70.txt $(OUT)/$(1)/sweep-250.txt pipelines/f0.gp
	gnuplot -e "out='$$@.tmp'; dir='$$(@D)'; fig='$(1)'; soil='$(2)'; emb='$(EMB)'; sleeper='$(SLEEPER)'" pipelines/f0.gp
	mv $$@.tmp $$@
endef
$(eval $(call f0fig,fig16,paper))
$(eval $(call f0fig,fig17,paper-lowperm))

# ---------------------------------------------------------------- sleeper forms
# The paper's (58) as printed (literal) against the force-conserving forms:
# Figure 5's velocity and Figure 6's pore pressure.
SLF := $(sort weak literal mortar $(SLEEPER))
$(OUT)/sleeper/vz-%.txt: $$(call hist,paper_250_0_w,$(EMB).$$*)
	@mkdir -p $(@D)
	$(BIN)/pvdump select=component:vz,receiver:y0:z0,hydraulic:permeable $< > $@.tmp
	mv $@.tmp $@
$(OUT)/sleeper/depth70-%.txt: $$(call hist,paper_70_0_sd,$(EMB).$$*)
	@mkdir -p $(@D)
	$(BIN)/pvstat measure=depth component=pf format=text $< > $@.tmp
	mv $@.tmp $@
$(OUT)/sleeper/depth250-%.txt: $$(call hist,paper_250_0_sd,$(EMB).$$*)
	@mkdir -p $(@D)
	$(BIN)/pvstat measure=depth component=pf format=text $< > $@.tmp
	mv $@.tmp $@
$(OUT)/sleeper/force.txt: $(foreach s,$(SLF),$(S)/paper_250_0_w/$(EMB).$(s).coupled.pv)
	@mkdir -p $(@D)
	for f in $^; do printf '%s ' $$f; $(BIN)/pvinfo stats=n $$f | awk -F= '/meta: q=/ { q = $$2 } \
	    /meta: couple.fz_ground=/ { split($$2, a, ","); if (q + 0 > 0 && !done) { print "q", q, "fz_ground", a[1]; done = 1 } }'; done > $@.tmp
	mv $@.tmp $@
$(OUT)/sleeper/sleeper.png: $(SLF:%=$(OUT)/sleeper/vz-%.txt) $(SLF:%=$(OUT)/sleeper/depth70-%.txt) $(SLF:%=$(OUT)/sleeper/depth250-%.txt) $(OUT)/sleeper/force.txt pipelines/sleeper.gp
	gnuplot -e "out='$@.tmp'; dir='$(@D)'; emb='$(EMB)'; forms='$(SLF)'" pipelines/sleeper.gp
	mv $@.tmp $@

# ---------------------------------------------------------------- summary
# The numbers docs/PAPER.md quotes, gathered from the tables.
$(OUT)/summary.txt: $(OUT)/waves-paper.txt $(OUT)/waves-paper-grains.txt $(OUT)/fig4/crit.txt $(OUT)/fig4-density/crit.txt \
    $(foreach f,fig5 fig8 fig9 fig12 fig13,$(OUT)/$(f)/peaks.txt) $(OUT)/sleeper/force.txt \
    $(foreach f,fig6 fig7 fig10 fig11 fig14 fig15,$(OUT)/$(f)/depth-70.txt $(OUT)/$(f)/depth-250.txt) \
    $(foreach f,fig16 fig17,$(OUT)/$(f)/sweep-70.txt $(OUT)/$(f)/sweep-250.txt) $(OUT)/fig3/peaks.txt $(F3)
	{ echo "# $(OUT): MODES=$(MODES) SLEEPER=$(SLEEPER) EMB=$(EMB) TRAIN=$(TRAIN) LW1=$(LW1) NQ1=$(NQ1) LW2=$(LW2) NQ2=$(NQ2)"; \
	  echo "## ground wave speeds [m/s] [km/h]: paper soil, then rho read as the grains'"; \
	  grep -v '^#' $(OUT)/waves-paper.txt; grep -v '^#' $(OUT)/waves-paper-grains.txt; \
	  echo "## Figure 4: critical speed (first maximum of the velocity) [m/s] [km/h] [/Vs], its value [m/s]"; grep -v '^#' $(OUT)/fig4/crit.txt; \
	  echo "## Figure 4 with rho read as the grains' (Vs of that soil)"; grep -v '^#' $(OUT)/fig4-density/crit.txt; \
	  echo "## Figure 3(a): peak embankment-top displacement at 70 km/h [m], t_peak [s]"; \
	  awk '{ print $$1, $$8, $$9 }' $(OUT)/fig3/peaks.txt; \
	  for e in paper paper-stiff; do paste $(OUT)/fig3/uz-fluidless-$$e.txt $(OUT)/fig3/uz-elastic-$$e.txt | \
	    awk -v e=$$e '!/^#/ && NF == 4 { d = $$2 - $$4; if (d < 0) d = -d; if (d > m) m = d; a = $$4 < 0 ? -$$4 : $$4; if (a > M) M = a } \
	        END { printf "fig3 %s: max |fluidless - elastic| / max |elastic| = %.2g\n", e, m / M }'; done; \
	  echo "## peak vertical velocity at the ground surface (y = 0, z = 0) [mm/s]"; \
	  for f in fig5 fig8 fig9 fig12 fig13; do awk -v f=$$f '$$1 == "vz" && $$2 == "y0:z0" { printf "%s %s %.4g mm/s at t = %.4g s\n", f, $$5, 1000 * $$7, $$8 }' $(OUT)/$$f/peaks.txt; done; \
	  echo "## sleeper forms: vertical force on the ground per newton of axle load at the smallest q > 0"; \
	  awk '{ print $$1, $$5 }' $(OUT)/sleeper/force.txt; \
	  echo "## maximum pore pressure versus depth: largest value [kPa] and its depth [m], value at the surface [kPa]"; \
	  for f in fig6 fig7 fig10 fig11 fig14 fig15; do for v in 70 250; do awk -v f=$$f -v v=$$v \
	    '/^# z/ { for (j = 2; j < NF; j++) { h[j] = $$(j + 1); sub(/\[.*/, "", h[j]) } nc = NF - 1; next } /^#/ || !NF || $$1 < 0 { next } \
	    { for (j = 2; j <= nc; j++) { if ($$j > m[j]) { m[j] = $$j; z[j] = $$1 } if ($$1 == 0) s[j] = $$j } \
	      if ($$1 > 0 && zc == "" && $$2 >= $$3) zc = $$1 } \
	    END { for (j = 2; j <= nc; j++) printf "%s %s km/h %s: max %.4g kPa at z = %g m, surface %.4g kPa\n", f, v, h[j], m[j] / 1000, z[j], s[j] / 1000; \
	        printf "%s %s km/h: impermeable/permeable maxima %.3g, permeable >= impermeable from z = %s m\n", f, v, m[3] / m[2], zc == "" ? "(never)" : zc }' \
	    $(OUT)/$$f/depth-$$v.txt; done; done; \
	  echo "## Figures 16-17: first local maximum and largest velocity versus f0"; \
	  for f in fig16 fig17; do for v in 70 250; do awk -v f=$$f -v v=$$v \
	    '/^# f0/ { for (j = 2; j < NF; j++) { h[j] = $$(j + 1); sub(/\[.*/, "", h[j]) } nc = NF - 1; next } /^#/ || !NF { next } \
	    { n++; x[n] = $$1; for (j = 2; j <= nc; j++) y[n, j] = $$j } \
	    END { for (j = 2; j <= nc; j++) { k = 0; g = 1; for (i = n; i >= 1; i--) { if (i > 1 && i < n && y[i, j] > y[i - 1, j] && y[i, j] >= y[i + 1, j]) k = i; if (y[i, j] > y[g, j]) g = i } \
	        printf "%s %s km/h %s: first maximum %s, largest %.4g mm/s at f0 = %g Hz\n", f, v, h[j], \
	            k ? sprintf("%.4g mm/s at f0 = %g Hz", 1000 * y[k, j], x[k]) : "none", 1000 * y[g, j], x[g] } }' \
	    $(OUT)/$$f/sweep-$$v.txt; done; done; } > $@.tmp
	mv $@.tmp $@
