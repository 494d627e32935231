# A soil of your own: the ground of soil.par (stiffer and less permeable than
# the paper's) against the paper's soil (Table 4) under the paper5 train at
# 250 km/h: wave speeds, the vertical velocity at the ground surface and the
# pore pressure 1 m and 3 m under the track, permeable and impermeable
# ground surface. README.md says what it shows and what to change.
#
#   make               full resolution into out/ (about 1.5 min on two cores)
#   make QUICK=1       low resolution into out-quick/ (a few seconds)
#   make SOIL=other.par      another soil file
HERE := $(abspath $(dir $(lastword $(MAKEFILE_LIST))))
include $(HERE)/../common.mk
SOIL ?= $(HERE)/soil.par
TRAIN ?= paper5
PAD ?= 8
SOILS := ref custom
# the pvkernel words of each soil: the reference is kernel.par's own soil
soilwords_ref :=
soilwords_custom := par=$(SOIL)
soildep_ref :=
soildep_custom := $(SOIL)
.PRECIOUS: $(OUT)/ground-%.pv $(OUT)/coupled-%.pv $(OUT)/history-%.pv
.SECONDEXPANSION:

all: $(OUT)/soils.png $(OUT)/compare.txt
	@echo "Custom soil$(if $(Q), (QUICK=1: low resolution)): $(SOIL) against kernel.par's soil, train=$(TRAIN), $(OUT)/"
	@awk '!/^#/ { printf "  %-6s V_s = %5.1f m/s, c_R = %5.1f m/s, V/c_R = %.2f: peak v_z %6.2f / %6.2f mm/s, max p_f at 1 m %5.2f / %5.2f kPa, at 3 m %5.2f / %5.2f kPa (permeable / impermeable)\n", \
	    $$1, $$2, $$3, $$4, $$5, $$6, $$7 / 1000, $$8 / 1000, $$9 / 1000, $$10 / 1000 }' $(OUT)/compare.txt
	@echo "  picture: $(OUT)/soils.png"

$(OUT)/ground-%.pv: $(HERE)/kernel.par $$(soildep_$$*) $(if $(Q),$(HERE)/quick.par)
	@mkdir -p $(@D)
	$(BIN)/pvkernel par=$(HERE)/kernel.par $(soilwords_$*) $(QPAR) threads=$(THREADS) > $@.tmp
	mv $@.tmp $@

$(OUT)/waves-%.txt: $(HERE)/kernel.par $$(soildep_$$*)
	@mkdir -p $(@D)
	$(call waves_cmd,par=$(HERE)/kernel.par $(soilwords_$*)) > $@.tmp
	mv $@.tmp $@

$(OUT)/coupled-%.pv: $(OUT)/ground-%.pv $(HERE)/couple.par
	$(BIN)/pvcouple par=$(HERE)/couple.par $< > $@.tmp
	mv $@.tmp $@

$(OUT)/history-%.pv: $(OUT)/coupled-%.pv
	$(BIN)/pvload train=$(TRAIN) $< | $(BIN)/pvifft components=vz,pf pad=$(PAD) > $@.tmp
	mv $@.tmp $@

$(OUT)/summary-%.txt: $(OUT)/history-%.pv
	$(BIN)/pvstat measure=peak format=text $< > $@.tmp
	mv $@.tmp $@

# v_z at the surface and p_f at 1 m, both cases: t, permeable, impermeable
$(OUT)/vz-%.txt: $(OUT)/history-%.pv
	$(BIN)/pvdump select=component:vz,receiver:y0:z0 $< | awk '/^#/ || !NF { next } { v[$$1, $$2] = $$3; if (!($$1 in seen)) { seen[$$1]; t[++n] = $$1 } } \
	    END { print "# t[s] permeable[m/s] impermeable[m/s]"; for (i = 1; i <= n; i++) print t[i], v[t[i], "permeable"], v[t[i], "impermeable"] }' > $@.tmp
	mv $@.tmp $@
$(OUT)/pf1-%.txt: $(OUT)/history-%.pv
	$(BIN)/pvdump select=component:pf,receiver:y0:z1 $< | awk '/^#/ || !NF { next } { v[$$1, $$2] = $$3; if (!($$1 in seen)) { seen[$$1]; t[++n] = $$1 } } \
	    END { print "# t[s] permeable[Pa] impermeable[Pa]"; for (i = 1; i <= n; i++) print t[i], v[t[i], "permeable"], v[t[i], "impermeable"] }' > $@.tmp
	mv $@.tmp $@

# One row per soil: V_s, c_R (undrained) [m/s], V / c_R, peak |v_z| at the
# surface [mm/s] and the largest |p_f| at 1 m and 3 m [Pa], permeable and
# impermeable ground surface
$(OUT)/compare.txt: $(SOILS:%=$(OUT)/waves-%.txt) $(SOILS:%=$(OUT)/summary-%.txt)
	echo "# soil Vs[m/s] cR[m/s] V/cR vz_perm[mm/s] vz_imp[mm/s] pf1_perm[Pa] pf1_imp[Pa] pf3_perm[Pa] pf3_imp[Pa]" > $@.tmp
	for s in $(SOILS); do \
	    v=$$($(BIN)/pvinfo stats=n $(OUT)/history-$$s.pv | awk -F= '/meta: load.speed=/ { v = $$2 } END { print v }'); \
	    awk -v s=$$s -v v=$$v 'FNR == 1 { file++ } file == 1 && $$1 == "Vs" { vs = $$2 } file == 1 && $$1 == "cR_undrained" { cr = $$2 } \
	    file == 2 && /^#/ { next } \
	    file == 2 && $$1 == "vz" && $$2 == "y0:z0" { vz[$$5] = 1000 * $$7 } \
	    file == 2 && $$1 == "pf" && $$2 == "y0:z1" { p1[$$5] = $$7 } file == 2 && $$1 == "pf" && $$2 == "y0:z3" { p3[$$5] = $$7 } \
	    END { printf "%s %.5g %.5g %.4f %.5g %.5g %.5g %.5g %.5g %.5g\n", s, vs, cr, v / cr, vz["permeable"], vz["impermeable"], \
	        p1["permeable"], p1["impermeable"], p3["permeable"], p3["impermeable"] }' \
	    $(OUT)/waves-$$s.txt $(OUT)/summary-$$s.txt; done >> $@.tmp
	mv $@.tmp $@

$(OUT)/soils.png: $(SOILS:%=$(OUT)/vz-%.txt) $(SOILS:%=$(OUT)/pf1-%.txt) $(OUT)/compare.txt $(HERE)/soils.gp
	gnuplot -e "out='$@.tmp'; dir='$(OUT)'; train='$(TRAIN)'; \
	    title='$(if $(Q),QUICK=1: low resolution (quick.par),full resolution (kernel.par))'" $(HERE)/soils.gp
	mv $@.tmp $@
