# Ground vibration from rail roughness: the one-third-octave ground velocity
# at 8, 16, 32 and 64 m from the track, quasi-static and dynamic parts, for
# the paper's soil and a layered site (mezher2016), at 100, 200 and 300 km/h
# (docs/ROUGHNESS.md). Per load frequency f0 of a grid (one per band centre, 1-80 Hz),
# the chain pvkernel f0= | pvcouple, pvrough (the ICE 3's dynamic axle forces
# through the track's moving receptances), pvload forces=; pvrlevels sums
# the grid with the roughness spectrum (FRA class 6 above 1.5 m, CNOSSOS-EU
# M below); pvrsample draws sample histories of the dynamic part and pvstat
# their passage measures. README.md says what it shows.
#
#   make               full resolution into out/ (about 20 min on two cores)
#   make QUICK=1       mezher2016 at 200 km/h, two frequencies, low resolution into out-quick/ (about 20 s)
#   make SITES=paper SPEEDS=150   other sites (presets or site files) and speeds (km/h)
#   make PERBAND=2     two (or 3) load frequencies per band instead of the centres
HERE := $(abspath $(dir $(lastword $(MAKEFILE_LIST))))
include $(HERE)/../common.mk
SITES ?= $(call pick,paper mezher2016,mezher2016)
SPEEDS ?= $(call pick,100 200 300,200)
# PERBAND=2 or 3: that many load frequencies per band, evenly in log f
PERBAND ?= 1
CENTRES := $(call pick,1 1.25 1.6 2 2.5 3.15 4 5 6.3 8 10 12.5 16 20 25 31.5 40 50 63 80,16 31.5)
FREQS ?= $(if $(filter 1,$(PERBAND)),$(CENTRES),$(shell awk -v n=$(PERBAND) 'BEGIN { split("$(CENTRES)", c, " "); \
    for (i = 1; i in c; i++) for (j = 0; j < n; j++) printf "%.4g ", c[i] * 2 ^ ((j + 0.5) / (3 * n) - 1 / 6) }'))
# random-phase sample histories per case, for the passage measures (KB_F, VdB)
REALISATIONS ?= $(call pick,20,4)
ROUGHNESS ?= fra6+cnossos-m
TRAIN ?= ice3
# the resolution: modes and quadrature; q up to 1.2 (QUICK 0.8) times the
# wave number of 50 m/s at max(f0, 10 Hz), over 400 m of track (twice the
# train: the receptances between its axles repeat every window, pvrough)
RES := $(call pick,modes=8 accuracy=1,modes=4 accuracy=1)
QF := $(call pick,1.2,0.8)
TRACK := 400
Y := 8,16,32,64
.SECONDARY:

CASES := $(foreach s,$(SITES),$(foreach v,$(SPEEDS),$(s)-$(v)))
all: $(CASES:%=$(OUT)/levels-%.txt) $(CASES:%=$(OUT)/passage-%.txt) $(OUT)/roughness.png
	@echo "Roughness$(if $(Q), (QUICK=1: low resolution)): $(TRAIN), sites $(SITES), speeds $(SPEEDS) km/h, f0 $(FREQS) Hz, roughness=$(ROUGHNESS), $(OUT)/"
	@for f in $(foreach s,$(SITES),$(foreach v,$(SPEEDS),$(OUT)/levels-$(s)-$(v).txt)); do \
	    awk -v f=$$(basename $$f .txt) '!/^#/ && $$1 > 3.9 { for (i = 3; i <= NF; i += 3) { d[i] += 10 ^ ($$i / 10); s[i] += 10 ^ ($$(i + 1) / 10) } } \
	    END { printf "  %-24s 4-80 Hz, VdB dynamic (quasi-static):", f; for (i = 3; i <= 12; i += 3) printf " %.1f (%.1f)", 10 * log(d[i]) / log(10) - 28.0967, 10 * log(s[i]) / log(10) - 28.0967; printf " at 8, 16, 32, 64 m\n" }' $$f; done
	@for c in $(CASES); do \
	    awk -v c=$$c '$$1 == "vz" && $$2 ~ /^y/ { n[$$2]++; k[$$2] += $$7; d[$$2] += $$14; if (!(($$2) in o)) o[$$2] = ++m } \
	    END { printf "  %-24s %d realisations, mean KB_Fmax (VdB):", c, n["y8:z0"]; \
	          for (r in o) w[o[r]] = r; for (i = 1; i <= m; i++) printf " %.3f (%.1f)", k[w[i]] / n[w[i]], d[w[i]] / n[w[i]]; printf " at 8, 16, 32, 64 m\n" }' $(OUT)/passage-$$c.txt; done
	@echo "  picture: $(OUT)/roughness.png"

# the streams of one site, speed and load frequency: $(OUT)/SITE-V/cF.pv
# (coupled), fF.pv (forces), lF.pv (loaded with them)
define case_rules
$(OUT)/$(1)-$(2)/c%.pv:
	@mkdir -p $$(@D)
	fmax=$$$$(awk -v f=$$* -v v=$(2) -v k=$(QF) 'BEGIN { g = f < 10 ? 10 : f; printf "%.6g", k * g * (v / 3.6) / 50 }'); \
	window=$$$$(awk -v v=$(2) 'BEGIN { printf "%.6g", $(TRACK) / (v / 3.6) }'); \
	$(BIN)/pvkernel soil=$(1) speed=$(2)km/h f0=$$* window=$$$$window fmax=$$$$fmax $(RES) y=$(Y) \
	    hydraulic=permeable threads=$(THREADS) | $(BIN)/pvcouple embankment=paper-stiff > $$@.tmp
	mv $$@.tmp $$@

$(OUT)/$(1)-$(2)/f%.pv: $(OUT)/$(1)-$(2)/c%.pv
	$(BIN)/pvrough train=$(TRAIN) $$< > $$@.tmp
	mv $$@.tmp $$@

$(OUT)/$(1)-$(2)/l%.pv: $(OUT)/$(1)-$(2)/c%.pv $(OUT)/$(1)-$(2)/f%.pv
	$(BIN)/pvload train=$(TRAIN) forces=$(OUT)/$(1)-$(2)/f$$*.pv $$< > $$@.tmp
	mv $$@.tmp $$@

# the quasi-static part: the constant axle loads' history
$(OUT)/$(1)-$(2)/static.pv:
	@mkdir -p $$(@D)
	$(BIN)/pvkernel soil=$(1) speed=$(2)km/h $(call pick,tol=1e-2,modes=4 accuracy=1 nq=512) window=$$$$(awk -v v=$(2) 'BEGIN { printf "%.6g", $(call pick,900,450) / (v / 3.6) }') \
	    y=$(Y) hydraulic=permeable threads=$(THREADS) | $(BIN)/pvcouple embankment=paper-stiff | \
	    $(BIN)/pvload train=$(TRAIN) | $(BIN)/pvifft components=vz warn=n > $$@.tmp
	mv $$@.tmp $$@

# sample histories of the dynamic part and their passage measures
$(OUT)/passage-$(1)-$(2).txt: $(FREQS:%=$(OUT)/$(1)-$(2)/l%.pv)
	$(BIN)/pvrsample roughness=$(ROUGHNESS) realisations=$(REALISATIONS) components=vz $$^ | \
	    $(BIN)/pvstat measure=passage format=text > $$@.tmp
	mv $$@.tmp $$@

$(OUT)/levels-$(1)-$(2).txt: $(FREQS:%=$(OUT)/$(1)-$(2)/l%.pv) $(OUT)/$(1)-$(2)/static.pv
	$(BIN)/pvrlevels roughness=$(ROUGHNESS) static=$(OUT)/$(1)-$(2)/static.pv \
	    $(FREQS:%=$(OUT)/$(1)-$(2)/l%.pv) > $$@.tmp
	mv $$@.tmp $$@
endef
$(foreach s,$(SITES),$(foreach v,$(SPEEDS),$(eval $(call case_rules,$(s),$(v)))))

$(OUT)/roughness.png: $(foreach s,$(SITES),$(foreach v,$(SPEEDS),$(OUT)/levels-$(s)-$(v).txt)) $(HERE)/roughness.gp
	gnuplot -e "out='$@.tmp'; dir='$(OUT)'; sites='$(SITES)'; speeds='$(SPEEDS)'; \
	    title='$(if $(Q),QUICK=1: low resolution,full resolution)'" $(HERE)/roughness.gp
	mv $@.tmp $@
