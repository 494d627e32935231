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
#   make fta           the FTA-style calibration (8 pvkernel runs; QUICK=1: about 25 s)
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

# make fta: the FTA's hybrid method as a calibration (not in `all`: 8
# pvkernel runs, a few minutes): the model's line transfer mobility TM_line
# of the bands 4-8 Hz at 16 m at both sites (a harmonic unit load at the
# band's centre moving at 0.1 m/s, as examples/assessment's fta), the
# measured passage's force density L_F = L_v - TM_line(existing site), and
# the new line's prediction from it, L_F + TM_line(new site), beside the
# model's direct prediction (docs/MEASURED.md, "Calibration")
.PHONY: fta
FTA_BANDS := 6 7 8 9
TM_TRACK := $(call pick,400,200)
TM_RES := $(call pick,modes=8 accuracy=2,modes=4 accuracy=1)

# the transfer per unit load of band M at SOIL: $(OUT)/tm-SOIL-M.pv
$(OUT)/tm-%.pv:
	@mkdir -p $(@D)
	soil=$*; soil=$${soil%-*}; m=$*; m=$${m##*-}; \
	f=$$(awk -v m=$$m 'BEGIN { printf "%.10g", 10 ^ (m / 10) }'); \
	nq=$$(awk -v f=$$f -v L=$(TM_TRACK) 'BEGIN { n = 6 * f * L / 50; p = 64; while (p < n) p *= 2; print p }'); \
	$(BIN)/pvkernel soil=$$soil speed=0.1 f0=$$f window=$$(( $(TM_TRACK) * 10 )) nq=$$nq $(TM_RES) y=16 \
	    hydraulic=permeable threads=$(THREADS) | $(BIN)/pvcouple embankment=paper-stiff | \
	    $(BIN)/pvload train=single force=1 | $(BIN)/pvifft components=vz kind=transfer > $@.tmp
	mv $@.tmp $@

# TM_line in dB re 1 (uin/s)/(lb/in^0.5) = 9.100e-10 (m/s)/(N/m^0.5), per band
$(OUT)/tm-%.txt: $(foreach m,$(FTA_BANDS),$(OUT)/tm-%-$(m).pv)
	for m in $(FTA_BANDS); do \
	    $(BIN)/pvdump select=quantity:line,component:vz,receiver:y16:z0 $(OUT)/tm-$*-$$m.pv | \
	    awk -v m=$$m '!/^#/ && NF { y = $$NF } END { ref = 2.54e-8 / (4.4482216152605 / sqrt(0.0254)); \
	        printf "%.4g %.2f\n", 10 ^ (m / 10), 20 * log(y / ref) / log(10) }'; \
	done > $@.tmp
	mv $@.tmp $@

$(OUT)/fta.txt: $(OUT)/tm-$(EXISTING_SOIL).txt $(OUT)/tm-$(PREDICTED_SOIL).txt $(OUT)/difference.txt
	{ echo "# FTA-style calibration at 16 m: L_F = L_v,measured - TM_line($(EXISTING_SOIL)); new line: L_F + TM_line($(PREDICTED_SOIL))"; \
	  echo "# f[Hz] TM_existing TM_new Lv_measured L_F Lv_new_from_L_F Lv_new_model from_L_F-model[dB]"; \
	  awk 'FILENAME == ARGV[1] { te[$$1 + 0] = $$2; next } FILENAME == ARGV[2] { tn[$$1 + 0] = $$2; next } \
	      !/^#/ { f = $$1 + 0; for (k in te) if (k / f > 0.97 && k / f < 1.03) { lf = $$2 - te[k]; \
	          printf "%s %.2f %.2f %.2f %.2f %.2f %.2f %+.2f\n", $$1, te[k], tn[k], $$2, lf, lf + tn[k], $$3, lf + tn[k] - $$3 } }' \
	      $(OUT)/tm-$(EXISTING_SOIL).txt $(OUT)/tm-$(PREDICTED_SOIL).txt $(OUT)/difference.txt; } > $@.tmp
	mv $@.tmp $@

fta: $(OUT)/fta.txt
	@grep "^#" $< | sed 's/^/  /'; grep -v "^#" $< | column -t | sed 's/^/  /'
