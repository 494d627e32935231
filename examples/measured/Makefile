# Measurement beside prediction (docs/MEASURED.md): the ICE 3 at 160 km/h,
# v_z 16 m from the track. The "measured" record is a MiniSEED file as a
# geophone's logger writes it (Steim-2 counts, 1e9 counts per m/s), read by
# pvimport like any logger's file; the prediction is the paper's soil.
# No measured record ships with the project: the record here is a stand-in,
# the same train predicted on the layered site crust and written as a
# logger would (pvexport), so that the recipe runs anywhere; put a real
# record in MEASURED= (and its channel in CHANNEL=, GAIN=) to use one.
# README.md says what it shows.
#
#   make               full resolution into out/ (about 40 s on two cores)
#   make QUICK=1       low resolution into out-quick/ (about 5 s)
#   make MEASURED=site.mseed CHANNEL=HHZ GAIN=1.2e9   a record of your own
HERE := $(abspath $(dir $(lastword $(MAKEFILE_LIST))))
include $(HERE)/../common.mk
TOL ?= 1e-2
RES := $(call pick,tol=$(TOL),nq=384 modes=4 accuracy=1)
TRACK := $(call pick,900,450)
SPEED := 160
MEASURED ?= $(OUT)/existing.mseed
CHANNEL ?= FHZ
GAIN ?= 1e9
PREDICTED_SOIL := paper
EXISTING_SOIL := crust

all: $(OUT)/measured.png $(OUT)/difference.txt $(OUT)/report.txt $(OUT)/passage-measured.txt $(OUT)/passage-predicted.txt
	@echo "Measured beside predicted$(if $(Q), (QUICK=1: low resolution)): ICE 3 at $(SPEED) km/h, v_z at 16 m, $(OUT)/"
	@awk '!/^#/ && $$2 == "y16:z0" { printf "  %-28s KB_Fmax %.4f  VdB %.2f\n", FNR == NR ? "measured ($(notdir $(MEASURED)))" : \
	    "predicted ($(PREDICTED_SOIL))", $$7, $$14 }' $(OUT)/passage-measured.txt $(OUT)/passage-predicted.txt
	@echo "  band differences (measured - predicted, dB): $(OUT)/difference.txt"
	@echo "  report (a timetable with the measured passage beside the prediction): $(OUT)/report.txt"
	@echo "  picture: $(OUT)/measured.png"

# one passage's history at 16 m on SOIL
$(OUT)/history-%.pv:
	@mkdir -p $(@D)
	window=$$(awk 'BEGIN { printf "%.6g", $(TRACK) / ($(SPEED) / 3.6) }'); \
	$(BIN)/pvkernel soil=$* speed=$(SPEED)km/h window=$$window $(RES) y=16 hydraulic=permeable threads=$(THREADS) | \
	    $(BIN)/pvcouple embankment=paper-stiff | $(BIN)/pvload train=ice3 | \
	    $(BIN)/pvifft components=vz align=train > $@.tmp
	mv $@.tmp $@

$(OUT)/predicted.pv: $(OUT)/history-$(PREDICTED_SOIL).pv
	cp $< $@.tmp
	mv $@.tmp $@

# the stand-in record: the existing site's prediction as a logger's file
$(OUT)/existing.mseed: $(OUT)/history-$(EXISTING_SOIL).pv
	$(BIN)/pvexport out=$@.tmp.mseed receiver=y16:z0 encoding=steim2 gain=$(GAIN) station=MEAS $<
	mv $@.tmp.mseed $@

# the measurement as pvimport reads any MiniSEED file: channel, receiver, gain
$(OUT)/measured.pv: $(MEASURED)
	$(BIN)/pvimport map=$(CHANNEL):vz@y16:z0 gain=$(GAIN) frame=0 $< > $@.tmp
	mv $@.tmp $@

$(OUT)/passage-%.txt: $(OUT)/%.pv
	$(BIN)/pvstat measure=passage component=vz format=text $< > $@.tmp
	mv $@.tmp $@

# one-third-octave levels (largest 1 s running rms, as the FTA's L_v) and running KB_F
$(OUT)/bands-%.txt: $(OUT)/%.pv
	$(BIN)/pvstat measure=bands component=vz tau=1 format=text $< > $@.tmp
	mv $@.tmp $@

$(OUT)/kbf-%.txt: $(OUT)/%.pv
	$(BIN)/pvstat measure=kbf component=vz format=text $< > $@.tmp
	mv $@.tmp $@

# per band: L_v measured, predicted (VdB) and their difference, the site's
# correction to the model (docs/MEASURED.md, "Calibration"); only the bands
# within 40 dB of the prediction's strongest (the others hold round-off)
$(OUT)/difference.txt: $(OUT)/bands-measured.txt $(OUT)/bands-predicted.txt
	awk 'BEGIN { print "# f[Hz] Lv_measured[VdB] Lv_predicted[VdB] measured-predicted[dB]" } \
	    /^#/ { next } NR == FNR { m[$$2] = $$3; next } ($$2 in m) && m[$$2] != "-inf" && $$3 != "-inf" { \
	    n++; f[n] = $$2; a[n] = m[$$2]; b[n] = $$3; if ($$3 > top) top = $$3 } \
	    END { for (i = 1; i <= n; i++) if (b[i] > top - 40) \
	        printf "%s %.2f %.2f %+.2f\n", f[i], a[i] - 28.0967, b[i] - 28.0967, a[i] - b[i] }' $^ > $@.tmp
	mv $@.tmp $@

$(OUT)/timetable.tt: $(HERE)/timetable.tt
	@mkdir -p $(@D)
	cp $< $@.tmp
	mv $@.tmp $@

$(OUT)/report.txt: $(OUT)/timetable.tt $(OUT)/measured.pv $(OUT)/predicted.pv
	$(BIN)/pvassess timetable=$< > $@.tmp
	mv $@.tmp $@

$(OUT)/measured.png: $(OUT)/difference.txt $(OUT)/kbf-measured.txt $(OUT)/kbf-predicted.txt $(HERE)/measured.gp
	gnuplot -e "out='$@.tmp'; dir='$(OUT)'; title='$(if $(Q),QUICK=1: low resolution,tol=$(TOL))'; \
	    rec='$(notdir $(MEASURED))'" $(HERE)/measured.gp
	mv $@.tmp $@
