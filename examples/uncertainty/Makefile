# Monte Carlo of a layered site's uncertain shear-wave speeds and damping
# (uncertainty.study, site.tmpl): the distribution of the ICE 3's KB_Fmax and
# FTA VdB at 16 m, their 95 % values with confidence intervals, and their
# convergence in the number of samples. README.md says what it shows.
#
#   make               400 samples into out/ (about 4 min on two cores)
#   make QUICK=1       16 samples at low resolution into out-quick/ (seconds)
#   make SAMPLES=1000  more samples: the first 400 are the same ones, only the new ones run
HERE := $(abspath $(dir $(lastword $(MAKEFILE_LIST))))
include $(HERE)/../common.mk
SAMPLES ?= $(call pick,400,16)
# QUICK=1: 128 q samples, 2 modes, the coarsest quadrature over 270 m of track
OVERRIDE = samples=$(SAMPLES)$(if $(Q),;res=nq=128 modes=2 accuracy=1;track=270)

all: $(OUT)/uncertainty.png
	@echo "Uncertainty$(if $(Q), (QUICK=1: low resolution)): $(SAMPLES) samples of the site, ICE 3 at 160 km/h, v_z at 16 m, $(OUT)/"
	@awk -F, 'NR == 1 { for (j = 1; j <= NF; j++) c[$$j] = j; next } \
	    { printf "  %-8s mean %.4g [%.4g, %.4g], sigma %.3g; p95 %.4g [%.4g, %.4g]; mean + 1.645 sigma %.4g [%.4g, %.4g]\n", \
	      $$c["measure"], $$c["mean"], $$c["mean_lo"], $$c["mean_hi"], $$c["sd"], $$c["p95"], $$c["p95_lo"], $$c["p95_hi"], \
	      $$c["mean+1.645sd"], $$c["mean+1.645sd_lo"], $$c["mean+1.645sd_hi"] }' $(OUT)/study/stats.csv
	@awk -F, 'NR > 1 { v[$$1] = v[$$1] sprintf(" %s: %.4g", $$2, $$6) } \
	    END { for (m in v) printf "  %-8s p95 against the sample count:%s\n", m, v[m] }' $(OUT)/study/convergence.csv | sort
	@echo "  picture: $(OUT)/uncertainty.png (and $(OUT)/study/plot-VdB.png)"

# the samples, each a case of the study kept in $(OUT)/study/cases/
$(OUT)/study/stats.csv: $(HERE)/uncertainty.study $(HERE)/site.tmpl FORCE
	@mkdir -p $(@D)
	$(BIN)/pvstudy run $(HERE)/uncertainty.study out=$(OUT)/study override='$(OVERRIDE)' > $(OUT)/study/run.txt
	$(BIN)/pvstudy collect $(HERE)/uncertainty.study out=$(OUT)/study override='$(OVERRIDE)' plot=VdB > /dev/null
FORCE:

$(OUT)/uncertainty.png: $(OUT)/study/stats.csv $(HERE)/uncertainty.gp
	gnuplot -e "out='$@.tmp'; dir='$(OUT)/study'; title='$(SAMPLES) samples$(if $(Q), (QUICK=1: low resolution))'" $(HERE)/uncertainty.gp
	mv $@.tmp $@
