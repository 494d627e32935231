# A train of your own: the freight train of freight.train (a locomotive and
# four wagons, 20 axles of 216-221 kN) against the paper's train (paper5, 20
# axles of 152 kN) on the same track and ground at 100 km/h, under the centre
# line and 10 m beside it. One pvkernel and pvcouple run serves both trains:
# the train enters only in pvload. README.md says what it shows and what to change.
#
#   make               full resolution into out/ (about 1.5 min on two cores)
#   make QUICK=1       low resolution into out-quick/ (a few seconds)
#   make TRAIN=mytrain.train REF=ice3   another train file, another reference
HERE := $(abspath $(dir $(lastword $(MAKEFILE_LIST))))
ONE_CASE := 1
include $(HERE)/../common.mk
TRAIN ?= $(HERE)/freight.train
REF ?= paper5
PAD ?= 8
# the train file is a prerequisite when it is a file (not a preset name)
TRAIN_DEP := $(wildcard $(TRAIN))
.PRECIOUS: $(OUT)/history-%.pv

all: $(OUT)/trains.png $(OUT)/compare.txt
	@echo "Custom train$(if $(Q), (QUICK=1: low resolution)): $(TRAIN) against $(REF), $(OUT)/"
	@awk '!/^#/ { gsub(/_/, " ", $$2); printf "  %-5s %-38s %2d axles, %6.2f m, %5.0f kN: peak v_z %7.3f mm/s (y = 0), %6.3f mm/s (y = 10 m); KB_Fmax %6.2f, %6.3f\n", \
	    $$1, $$2, $$3, $$4, $$5, $$6, $$7, $$8, $$9 }' $(OUT)/compare.txt
	@awk '$$1 == "train" { for (i = 6; i <= 9; i++) a[i] = $$i } $$1 == "ref" { for (i = 6; i <= 9; i++) b[i] = $$i } \
	    END { printf "  train / ref: peak v_z %.3f (y = 0), %.3f (y = 10 m); KB_Fmax %.3f, %.3f\n", a[6] / b[6], a[7] / b[7], a[8] / b[8], a[9] / b[9] }' $(OUT)/compare.txt
	@echo "  picture: $(OUT)/trains.png"

# the trains as pvload reads them (a file is checked line by line here)
$(OUT)/train.txt: $(TRAIN_DEP)
	@mkdir -p $(@D)
	$(BIN)/pvload train=$(TRAIN) print=y > $@.tmp
	mv $@.tmp $@
$(OUT)/ref.txt:
	@mkdir -p $(@D)
	$(BIN)/pvload train=$(REF) print=y > $@.tmp
	mv $@.tmp $@

$(OUT)/history-train.pv: $(OUT)/coupled.pv $(TRAIN_DEP)
	$(BIN)/pvload train=$(TRAIN) $< | $(BIN)/pvifft components=vz pad=$(PAD) > $@.tmp
	mv $@.tmp $@
$(OUT)/history-ref.pv: $(OUT)/coupled.pv
	$(BIN)/pvload train=$(REF) $< | $(BIN)/pvifft components=vz pad=$(PAD) > $@.tmp
	mv $@.tmp $@

$(OUT)/summary-%.txt: $(OUT)/history-%.pv
	$(BIN)/pvstat measure=summary format=text $< > $@.tmp
	mv $@.tmp $@

# v_z at receiver y0 (y0:z0) or y10 (y10:z0); each history's time axis is
# centred on its own train's passage (pvifft align=train)
$(OUT)/vz-train-%.txt: $(OUT)/history-train.pv
	$(BIN)/pvdump select=component:vz,receiver:$*:z0,hydraulic:permeable $< > $@.tmp
	mv $@.tmp $@
$(OUT)/vz-ref-%.txt: $(OUT)/history-ref.pv
	$(BIN)/pvdump select=component:vz,receiver:$*:z0,hydraulic:permeable $< > $@.tmp
	mv $@.tmp $@

# One row per train: which, name, axles, first to last axle [m], total load
# [kN], peak |v_z| [mm/s] at y = 0 and y = 10 m, KB_Fmax at y = 0 and 10 m
$(OUT)/compare.txt: $(OUT)/train.txt $(OUT)/ref.txt $(OUT)/summary-train.txt $(OUT)/summary-ref.txt
	echo "# which name axles length[m] total_load[kN] peak_vz_y0[mm/s] peak_vz_y10[mm/s] KB_Fmax_y0 KB_Fmax_y10" > $@.tmp
	for w in train ref; do awk -v w=$$w 'FNR == 1 { file++ } \
	    file == 1 && /^name / { sub(/^name +/, ""); gsub(/ /, "_"); name = $$0 } \
	    file == 1 && /^# [0-9]+ axles,/ { ax = $$2; len = $$4; tot = $$(NF - 1) } \
	    file == 2 && $$1 == "vz" && $$2 == "y0:z0" { p0 = $$7; k0 = $$10 } \
	    file == 2 && $$1 == "vz" && $$2 == "y10:z0" { p1 = $$7; k1 = $$10 } \
	    END { printf "%s %s %d %.6g %.6g %.6g %.6g %.6g %.6g\n", w, name, ax, len, tot, 1000 * p0, 1000 * p1, k0, k1 }' \
	    $(OUT)/$$w.txt $(OUT)/summary-$$w.txt; done >> $@.tmp
	mv $@.tmp $@

$(OUT)/trains.png: $(foreach w,train ref,$(foreach r,y0 y10,$(OUT)/vz-$(w)-$(r).txt)) $(OUT)/compare.txt $(HERE)/trains.gp
	gnuplot -e "out='$@.tmp'; dir='$(OUT)'; \
	    title='$(if $(Q),QUICK=1: low resolution (quick.par),full resolution (kernel.par))'" $(HERE)/trains.gp
	mv $@.tmp $@
