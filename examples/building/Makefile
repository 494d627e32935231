# Into the building (docs/BUILDING.md): a two-storey masonry house and a
# five-storey building at 16 m from the track, on the paper's soil and a
# layered site (mezher2016), under the ICE 3 at 160 km/h. The free field at
# 16 m against the foundation against a floor, by the physical model
# (pvbuild: a rigid foundation on the same ground, a floor resonator) and by
# the manuals' factors (FTA, the German chain's shape), with the assessment
# verdicts at each (pvassess) and both transfers per band. README.md says
# what it shows.
#
#   make               full resolution into out/
#   make QUICK=1       low resolution into out-quick/
#   make SITES=paper   one site only
HERE := $(abspath $(dir $(lastword $(MAKEFILE_LIST))))
include $(HERE)/../common.mk
SITES ?= paper mezher2016
TOL ?= 1e-2
RES := $(call pick,tol=$(TOL),nq=384 modes=4 accuracy=1)
TRACK := $(call pick,900,450)
# the foundation's compliance grid to 400 Hz (QUICK=1: 100 Hz, held above)
BRES := $(call pick,fmax=400,fmax=100)
# the footprints' Gauss-Chebyshev nodes (3 each) across the track about 16 m:
# 16 +- 4 cos(pi/6) for the house (8 m wide), 16 +- 6 cos(pi/6) for the block (12 m)
Y := 10.80384757729337,12.53589838486225,16,19.46410161513775,21.19615242270663
# the buildings: footprint, mass, storeys, the floor assessed, its resonance,
# and the manuals' preset beside it
HOUSE := width=8 length=10 mass=2.4e5 storeys=2 floor=1 f0=20 zeta=0.05
BLOCK := width=12 length=20 mass=1.44e6 storeys=5 floor=2 f0=15 zeta=0.04
FTA_house := fta-masonry
FTA_block := fta-masonry-spread
BUILDINGS := house block
WHERE := free house-foundation house-floor house-fta-foundation house-fta-floor \
    block-foundation block-floor block-fta-foundation block-fta-floor
# every intermediate (histories, timetables, reports) stays for a look
.SECONDARY:

all: $(SITES:%=$(OUT)/summary-%.txt) $(foreach s,$(SITES),$(BUILDINGS:%=$(OUT)/bands-$(s)-%.txt)) $(OUT)/building.png
	@echo "Building$(if $(Q), (QUICK=1: low resolution)): ICE 3 at 160 km/h, 16 m, sites $(SITES), $(OUT)/"
	@for s in $(SITES); do echo "  $$s:"; sed 's/^/    /' $(OUT)/summary-$$s.txt; done
	@echo "  picture: $(OUT)/building.png"

# the free field at the nodes (and the track), one passage
$(OUT)/%/ff.pv:
	@mkdir -p $(@D)
	window=$$(awk 'BEGIN { printf "%.6g", $(TRACK) / (160 / 3.6) }'); \
	$(BIN)/pvkernel soil=$* speed=160km/h window=$$window $(RES) y=$(Y) hydraulic=permeable threads=$(THREADS) | \
	    $(BIN)/pvcouple embankment=paper-stiff | $(BIN)/pvload train=ice3 | \
	    $(BIN)/pvifft components=vx,vy,vz align=train warn=n > $@.tmp
	mv $@.tmp $@

# the free field at 16 m alone (a massless point: exactly the receiver's history)
$(OUT)/%/free.pv: $(OUT)/%/ff.pv
	$(BIN)/pvbuild y0=16 nodes=1 width=1 passage=off at=foundation $< > $@.tmp
	mv $@.tmp $@

define building_rules
$(OUT)/%/$(1)-foundation.pv: $(OUT)/%/ff.pv
	$(BIN)/pvbuild $(BRES) y0=16 $($(2)) at=foundation $$< > $$@.tmp
	mv $$@.tmp $$@
$(OUT)/%/$(1)-floor.pv: $(OUT)/%/ff.pv
	$(BIN)/pvbuild $(BRES) y0=16 $($(2)) $$< > $$@.tmp
	mv $$@.tmp $$@
$(OUT)/%/$(1)-fta-foundation.pv: $(OUT)/%/free.pv
	$(BIN)/pvbuild model=empirical building=$(FTA_$(1)) at=foundation $$< > $$@.tmp
	mv $$@.tmp $$@
$(OUT)/%/$(1)-fta-floor.pv: $(OUT)/%/free.pv
	$(BIN)/pvbuild model=empirical building=$(FTA_$(1)) $($(2)) $$< > $$@.tmp
	mv $$@.tmp $$@
# per band: the physical transfer with the passage average (constant loads) and
# without it (what a dynamic, wave-borne field would meet), the FTA's and the
# German chain's factors
$(OUT)/bands-%-$(1).txt: $(OUT)/%/ff.pv
	$(BIN)/pvbuild print=bands $(BRES) y0=16 $($(2)) building=$(FTA_$(1)) $$< > $$@.a
	$(BIN)/pvbuild print=bands $(BRES) y0=16 $($(2)) building=de-strip-concrete passage=off $$< > $$@.b
	{ echo "# $(1) at 16 m, $$*: transfer from the free field per band, dB (vertical; docs/BUILDING.md)"; \
	  echo "# $($(2)); FTA: $(FTA_$(1)); DE: de-strip-concrete"; \
	  echo "# f[Hz] f_nominal phys_foundation phys_floor phys_foundation_nopassage phys_floor_nopassage fta_foundation fta_floor de_foundation de_floor"; \
	  paste $$@.a $$@.b | awk '!/^#/ { print $$$$1, $$$$2, $$$$3, $$$$4, $$$$9, $$$$10, $$$$5, $$$$6, $$$$11, $$$$12 }'; } > $$@.tmp
	rm -f $$@.a $$@.b
	mv $$@.tmp $$@
endef
$(eval $(call building_rules,house,HOUSE))
$(eval $(call building_rules,block,BLOCK))

# a timetable per history (the ICE 3, 120 passages by day, 16 by night) and its report
$(OUT)/%.tt:
	@mkdir -p $(@D)
	printf 'passage train=ice3 speed=160km/h day=120 night=16 history=%s.pv\n' $(notdir $*) > $@.tmp
	mv $@.tmp $@
$(OUT)/%.report: $(OUT)/%.tt $(OUT)/%.pv
	$(BIN)/pvassess timetable=$< > $@.tmp
	mv $@.tmp $@

# one row per place: KB_Fmax (night) and DIN 4150-2's verdict, VdB and FTA's
$(OUT)/summary-%.txt: $(foreach w,$(WHERE),$(OUT)/%/$(w).report)
	{ printf '# %-22s %8s %9s %7s %9s\n' where KB_Fmax DIN_night VdB FTA; \
	  for w in $(WHERE); do \
	    awk -v w=$$w 'function last(s,  n, a) { n = split(s, a, /  +/); return a[n] } \
	      /^KB_Fmax night/ { kb = last($$0) } /^## DIN/ { sec = "din" } /^## FTA/ { sec = "fta" } \
	      /^verdict night/ && sec == "din" { din = last($$0) } /^VdB/ { vdb = last($$0) } \
	      /^verdict / && sec == "fta" && !fv { fv = last($$0) } \
	      END { gsub(/ /, "-", din); gsub(/ /, "-", fv); printf "  %-22s %8s %9s %7s %9s\n", w, kb, din, vdb, fv }' $(OUT)/$*/$$w.report; \
	  done; } > $@.tmp
	mv $@.tmp $@

$(OUT)/building.png: $(foreach s,$(SITES),$(BUILDINGS:%=$(OUT)/bands-$(s)-%.txt)) $(HERE)/building.gp
	gnuplot -e "out='$@.tmp'; dir='$(OUT)'; sites='$(SITES)'; \
	    title='$(if $(Q),QUICK=1: low resolution,tol=$(TOL))'" $(HERE)/building.gp
	mv $@.tmp $@
