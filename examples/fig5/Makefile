# The paper's Figure 5 case: a train of five high-speed cars at 250 km/h,
# constant axle loads, on the Table 2 track, the Table 3 embankment (read as
# 54 MPa) and the Table 4 saturated ground, for the three hydraulic cases;
# the vertical velocity at the ground surface under the centre line as a time
# history and a spectrum. README.md says what it shows and what to change.
#
#   make               full resolution into out/ (about 40 s on two cores)
#   make QUICK=1       low resolution into out-quick/ (a few seconds)
#   make OUT=dir TRAIN=ice3 PAD=4    other variables
HERE := $(abspath $(dir $(lastword $(MAKEFILE_LIST))))
ONE_CASE := 1
VZ_CASE := 1
include $(HERE)/../common.mk
TRAIN ?= paper5
PAD ?= 8
CASES := permeable impermeable impermeable-dpdz
FMAX ?= 40

all: $(OUT)/fig5.png $(OUT)/peaks.txt $(OUT)/spectral-peaks.txt
	@echo "Figure 5 case$(if $(Q), (QUICK=1: low resolution)): train=$(TRAIN), $(OUT)/"
	@awk '$$1 == "vz" && $$2 == "y0:z0" { printf "  peak v_z at the ground surface, %-16s %6.1f mm/s at t = %+.3f s\n", $$5, 1000 * $$7, $$8 }' $(OUT)/peaks.txt
	@awk '!/^#/ { printf "%s%.2f", n++ ? ", " : "  largest spectral peaks (permeable) [Hz]: ", $$1 } END { print "" }' $(OUT)/spectral-peaks.txt
	@echo "  picture: $(OUT)/fig5.png"

$(OUT)/peaks.txt: $(OUT)/history.pv
	$(BIN)/pvstat measure=summary format=text $< > $@.tmp
	mv $@.tmp $@

# The five largest local maxima of |v_z(f)| below FMAX (permeable case), by frequency
$(OUT)/spectral-peaks.txt: $(OUT)/spec-permeable.txt
	awk -v fmax=$(FMAX) '!/^#/ && NF == 5 { n++; f[n] = $$1; a[n] = $$4 } \
	    END { for (i = 2; i < n; i++) if (f[i] <= fmax && a[i] > a[i - 1] && a[i] >= a[i + 1]) print f[i], a[i] }' $< | \
	    sort -k2,2gr | head -5 | sort -k1,1g | \
	    { echo "# f[Hz] |vz(f)|[m/s/Hz]: the five largest local maxima below $(FMAX) Hz, permeable"; cat; } > $@.tmp
	mv $@.tmp $@

$(OUT)/fig5.png: $(CASES:%=$(OUT)/vz-%.txt) $(CASES:%=$(OUT)/spec-%.txt) $(OUT)/peaks.txt $(HERE)/fig5.gp
	gnuplot -e "out='$@.tmp'; dir='$(OUT)'; train='$(TRAIN)'; fmax=$(FMAX); \
	    title='$(if $(Q),QUICK=1: low resolution (quick.par),full resolution (kernel.par))'" $(HERE)/fig5.gp
	mv $@.tmp $@
