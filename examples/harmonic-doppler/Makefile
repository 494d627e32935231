# A harmonic load and its Doppler band: one axle carrying F cos(2 pi f0 t),
# f0 = 20 Hz, at 70 km/h; the receiver on the ground surface under the
# centre line hears the Rayleigh waves between f0 / (1 + V/c_R) and
# f0 / (1 - V/c_R). README.md says what it shows and what to change.
#
#   make               full resolution into out/ (about 25 s on two cores)
#   make QUICK=1       low resolution into out-quick/ (a few seconds)
#   make TRAIN=paper5 FORCE=   the paper's train instead of one 152 kN axle
HERE := $(abspath $(dir $(lastword $(MAKEFILE_LIST))))
ONE_CASE := 1
VZ_CASE := 1
include $(HERE)/../common.mk
TRAIN ?= single
FORCE ?= 152kN
PAD ?= 8
# the time-domain Doppler estimate: zero crossings while the load is X1 to X2
# metres ahead of the receiver, and after the last axle passed, X1 to X2 behind
X1 ?= 6
X2 ?= 25
CASES := permeable impermeable

all: $(OUT)/doppler.png $(OUT)/band.txt
	@echo "Harmonic load and Doppler band$(if $(Q), (QUICK=1: low resolution)): train=$(TRAIN)$(if $(FORCE), force=$(FORCE)), $(OUT)/"
	@awk '!/^#/ { printf "  %-11s f0 = %g Hz, V = %.2f m/s, c_R = %.2f m/s: band f0/(1+V/c_R) = %.2f to f0/(1-V/c_R) = %s Hz\n", $$1, $$2, $$3, $$4, $$5, $$6 == "inf" ? "inf" : sprintf("%.2f", $$6); \
	    printf "  %-11s %.1f %% of the energy of |v_z(f)|^2 in the band, spectral peak %.2f Hz; heard ahead %.1f Hz, behind %.1f Hz; peak v_z %.2f mm/s\n", "", 100 * $$7, $$8, $$9, $$10, 1000 * $$11 }' $(OUT)/band.txt
	@echo "  picture: $(OUT)/doppler.png"

$(OUT)/waves.txt: $(HERE)/kernel.par
	@mkdir -p $(@D)
	$(call waves_cmd,par=$(HERE)/kernel.par) > $@.tmp
	mv $@.tmp $@

# The load's speed, frequency and train length as the streams record them
$(OUT)/load.txt: $(OUT)/history.pv
	$(BIN)/pvinfo stats=n $< | awk -F= '/meta: load.speed=/ { v = $$2 } /meta: load.omega=/ { w = $$2 } /meta: train.length=/ { l = $$2 } \
	    END { printf "speed %.12g\nf0 %.12g\nlength %.12g\n", v, w / (2 * atan2(0, -1)), l }' > $@.tmp
	mv $@.tmp $@

# Per case: f0, V, c_R, the band's limits (f_hi "inf" when V >= c_R), the
# fraction of the energy of |v_z(f)|^2 in the band, the frequency of the
# spectral peak, the frequencies heard ahead of the load and behind the
# train (zero crossings of v_z(t) / 2 over the time the first axle needs from
# X2 to X1 metres ahead, and the last from X1 to X2 metres behind) and the peak |v_z|.
$(OUT)/band.txt: $(CASES:%=$(OUT)/spec-%.txt) $(CASES:%=$(OUT)/vz-%.txt) $(OUT)/waves.txt $(OUT)/load.txt
	cr=$$(awk '$$1 == "cR_undrained" { print $$2 }' $(OUT)/waves.txt); \
	v=$$(awk '$$1 == "speed" { print $$2 }' $(OUT)/load.txt); \
	f0=$$(awk '$$1 == "f0" { print $$2 }' $(OUT)/load.txt); \
	len=$$(awk '$$1 == "length" { print $$2 }' $(OUT)/load.txt); \
	echo "# case f0[Hz] V[m/s] cR[m/s] f_lo[Hz] f_hi[Hz] energy_in_band peak_f[Hz] f_ahead[Hz] f_behind[Hz] peak_vz[m/s]" > $@.tmp; \
	for c in $(CASES); do awk -v c=$$c -v cr=$$cr -v V=$$v -v f0=$$f0 -v L=$$len -v x1=$(X1) -v x2=$(X2) \
	    'FNR == 1 { file++ } /^#/ || !NF { next } \
	    file == 1 { e = $$4 * $$4; tot += e; if ($$1 >= flo && (sup || $$1 <= fhi)) band += e; if (e > m) { m = e; fm = $$1 } } \
	    file == 2 { a = $$2 < 0 ? -$$2 : $$2; if (a > pk) pk = a; \
	        if (np && ($$2 > 0) != (p > 0)) { if ($$1 > -x2 / V && $$1 < -x1 / V) za++; if ($$1 > (L + x1) / V && $$1 < (L + x2) / V) zb++ } p = $$2; np++ } \
	    BEGIN { flo = f0 / (1 + V / cr); sup = (V >= cr); fhi = sup ? 0 : f0 / (1 - V / cr) } \
	    END { dt = (x2 - x1) / V; printf "%s %.6g %.6g %.6g %.6g %s %.6f %.6g %.4g %.4g %.6g\n", c, f0, V, cr, flo, sup ? "inf" : sprintf("%.6g", fhi), \
	        band / tot, fm, za / (2 * dt), zb / (2 * dt), pk }' $(OUT)/spec-$$c.txt $(OUT)/vz-$$c.txt; done >> $@.tmp
	mv $@.tmp $@

$(OUT)/doppler.png: $(CASES:%=$(OUT)/spec-%.txt) $(CASES:%=$(OUT)/vz-%.txt) $(OUT)/band.txt $(OUT)/load.txt $(HERE)/doppler.gp
	gnuplot -e "out='$@.tmp'; dir='$(OUT)'; train='$(TRAIN)$(if $(FORCE), $(FORCE))'; x1=$(X1); x2=$(X2); \
	    L=$$(awk '$$1 == "length" { print $$2 }' $(OUT)/load.txt); \
	    title='$(if $(Q),QUICK=1: low resolution (quick.par),full resolution (kernel.par))'" $(HERE)/doppler.gp
	mv $@.tmp $@
