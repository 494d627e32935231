# porovib build. `make` builds every tool into bin/; see README.md for targets.
# Objects of each build variant live under build/<variant>/ so that the
# sanitizer build never mixes with the release build.

CC      ?= cc
reverse = $(if $(1),$(call reverse,$(wordlist 2,$(words $(1)),$(1))) $(firstword $(1)))
PREFIX  ?= /usr/local
MANDIR  ?= $(PREFIX)/share/man
BASHCOMPDIR ?= $(PREFIX)/share/bash-completion/completions
VARIANT ?= rel
B       := build/$(VARIANT)

PKGS := fftw3 lapacke openblas zlib sndfile mseed
PKG_MISSING := $(shell for p in $(PKGS); do pkg-config --exists $$p 2>/dev/null || echo $$p; done)
ifneq ($(strip $(PKG_MISSING)),)
ifeq ($(filter clean,$(MAKECMDGOALS)),)
$(error missing build dependencies: $(PKG_MISSING). On Debian: apt-get install pkg-config libfftw3-dev liblapacke-dev libopenblas-dev zlib1g-dev libsndfile1-dev libmseed-dev)
endif
endif

# CFLAGS, CPPFLAGS, LDFLAGS and LDLIBS are the user's (`make CFLAGS=-O0`
# replaces CFLAGS whole). What the build needs, the language level, the
# warnings, the include paths and the libraries, is in PV_* variables that
# no command-line setting replaces; the variant's own flags come last.
OPT      ?= -O2
CFLAGS   ?= $(OPT) -g
# The library's layers, lowest first (docs/ARCHITECTURE.md): each folder of
# lib/ is one archive, and a folder includes only from the layers that
# tests/layers.sh allows it (make check fails on a wrong-way include).
LAYERS      := base frames record ground track load measure signal building chain cli study
PV_CPPFLAGS := -D_XOPEN_SOURCE=700 $(LAYERS:%=-Ilib/%) $(shell pkg-config --cflags $(PKGS) 2>/dev/null)
PV_CFLAGS   := -std=c11 -Wall -Wextra
# Libraries by need: only the tools that do linear algebra link OpenBLAS and
# LAPACKE, only those that transform histories link FFTW (tests link all).
LIBS_BASE   := $(shell pkg-config --libs zlib 2>/dev/null) -lm -lpthread
LIBS_FFT    := $(shell pkg-config --libs fftw3 2>/dev/null)
LIBS_LA     := $(shell pkg-config --libs lapacke openblas 2>/dev/null)
LIBS_REC    := $(shell pkg-config --libs sndfile mseed 2>/dev/null)
LA_TOOLS    := pvkernel pvcouple pvdisp pvbuild
FFT_TOOLS   := pvifft pvstat pvassess pvrlevels pvrsample pvbuild
# measured records: only the tools that read or write WAV/FLAC and MiniSEED link libsndfile and libmseed
REC_TOOLS   := pvimport pvexport
PV_LDLIBS   := $(LIBS_LA) $(LIBS_FFT) $(LIBS_REC) $(LIBS_BASE)
SANFLAGS := -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
PV_VARIANT_CFLAGS :=
PV_VARIANT_LDFLAGS :=

ifeq ($(VARIANT),asan)
PV_VARIANT_CFLAGS  := $(SANFLAGS) -O1
PV_VARIANT_LDFLAGS := $(SANFLAGS)
endif

# The build's version, carried by --version and every history line as
# PV_VERSION = release "+" this (lib/pv_common.h): `git describe` at the top
# of a git checkout, else the first line of a VERSION file (for a tree
# without git), else "unknown". Only characters [A-Za-z0-9._+-] are kept, so
# that it stays one word of a history line. It reaches only the files that
# use PV_VERSION, through $(B)/pv_version.h, which is rewritten only when the
# version changes: a new commit recompiles those few files, nothing else.
PV_BUILD_VERSION := $(shell { { [ -z "$$(git rev-parse --show-prefix 2>/dev/null)" ] && \
    git rev-parse --is-inside-work-tree >/dev/null 2>&1 && git describe --always --dirty --tags 2>/dev/null; } || \
    head -n 1 VERSION 2>/dev/null; } | head -n 1 | tr -cd 'A-Za-z0-9._+-')
ifeq ($(PV_BUILD_VERSION),)
PV_BUILD_VERSION := unknown
endif

LIB_SRC   := $(sort $(foreach l,$(LAYERS),$(wildcard lib/$(l)/*.c)))
TOOL_SRC  := $(sort $(wildcard tools/*.c))
TEST_SRC  := $(sort $(wildcard tests/unit/*.c))
BENCH_SRC := $(sort $(wildcard tests/bench/*.c))

LIB_OBJ   := $(LIB_SRC:%.c=$(B)/%.o)
TOOL_OBJ  := $(TOOL_SRC:%.c=$(B)/%.o)
TEST_OBJ  := $(TEST_SRC:%.c=$(B)/%.o)
BENCH_OBJ := $(BENCH_SRC:%.c=$(B)/%.o)
# archives in link order: a layer before the layers it uses
LIBPV     := $(foreach l,$(call reverse,$(LAYERS)),$(B)/lib/libpv$(l).a)
TOOLS     := $(TOOL_SRC:tools/%.c=$(B)/bin/%)
TESTS     := $(TEST_SRC:tests/unit/%.c=$(B)/tests/%)
BENCHES   := $(BENCH_SRC:tests/bench/%.c=$(B)/bench/%)
# each tool's manual page and bash completion, written by the tool from its
# parameter table (--man, --completion); porovib(7) from share/
MAN1      := $(TOOLS:$(B)/bin/%=$(B)/share/man/man1/%.1)
MAN7      := $(B)/share/man/man7/porovib.7
BASHCOMP  := $(TOOLS:$(B)/bin/%=$(B)/share/bash-completion/completions/%)
VERSION_H := $(B)/pv_version.h
VERSION_OBJ := $(patsubst %.c,$(B)/%.o,$(shell grep -l PV_VERSION /dev/null $(LIB_SRC) $(TOOL_SRC) $(TEST_SRC) $(BENCH_SRC) 2>/dev/null))

.PHONY: all tools man uninstall tests check check-sanitize bench demo paper leaky mixed layered ledsgard assess roughness building uncertainty measured examples examples-quick fuzz install clean version FORCE
.DELETE_ON_ERROR:

# bin/ holds copies of the release tools; install -C -m 755 copies only what
# differs and restores the mode of a copy that lost it (cp -f would keep it).
all: tools man
ifeq ($(VARIANT),rel)
	@mkdir -p bin && for t in $(TOOLS); do install -C -m 755 $$t bin/ || exit 1; done
endif

tools: $(TOOLS)
man: $(MAN1) $(MAN7) $(BASHCOMP)
tests: $(TESTS) tools man

$(B)/%.o: %.c
	@mkdir -p $(dir $@)
	$(CC) $(PV_CPPFLAGS) $(CPPFLAGS) $(PV_CFLAGS) $(CFLAGS) $(PV_VARIANT_CFLAGS) $(PV_VERSION_FLAGS) $(PV_CX_FLAGS) -MMD -MP -c $< -o $@

# the ground's complex arithmetic: moduli from 1e-12 to 1e12, so the
# textbook division (no rescaling, no Annex G special cases) is safe and
# inlined instead of a libgcc call per operation (measured in make bench);
# every file of the media, their waves, solver and kinds, and the projection
CX_LIMITED  := medium waves smallsolve groundfreq green halfspace layered projection footprint
$(CX_LIMITED:%=$(B)/lib/ground/%.o): PV_CX_FLAGS = -fcx-limited-range

$(VERSION_OBJ): $(VERSION_H)
$(VERSION_OBJ): PV_VERSION_FLAGS = -include $(VERSION_H)

$(VERSION_H): FORCE
	@mkdir -p $(dir $@)
	@line='#define PV_VERSION_BUILD "$(PV_BUILD_VERSION)"'; \
	    [ "$$(cat $@ 2>/dev/null)" = "$$line" ] || printf '%s\n' "$$line" > $@

version:
	@echo $(PV_BUILD_VERSION)

define layer_archive
$(B)/lib/libpv$(1).a: $(patsubst %.c,$(B)/%.o,$(wildcard lib/$(1)/*.c))
	@rm -f $$@
	ar rcs $$@ $$^
endef
$(foreach l,$(LAYERS),$(eval $(call layer_archive,$(l))))

# Static pattern rules: each object is a named prerequisite, not an
# intermediate file that make would delete after the first build (and, once
# the .d files name it, rebuild on the second).
$(TOOLS): $(B)/bin/%: $(B)/tools/%.o $(LIBPV)
	@mkdir -p $(dir $@)
	$(CC) $(PV_VARIANT_LDFLAGS) $(LDFLAGS) $^ $(if $(filter $*,$(LA_TOOLS)),$(LIBS_LA)) \
	    $(if $(filter $*,$(FFT_TOOLS)),$(LIBS_FFT)) $(if $(filter $*,$(REC_TOOLS)),$(LIBS_REC)) $(LIBS_BASE) $(LDLIBS) -o $@

$(MAN1): $(B)/share/man/man1/%.1: $(B)/bin/%
	@mkdir -p $(dir $@)
	@$< --man > $@
$(BASHCOMP): $(B)/share/bash-completion/completions/%: $(B)/bin/%
	@mkdir -p $(dir $@)
	@$< --completion > $@
$(MAN7): share/porovib.7.in share/porovib7.sh $(TOOLS)
	@mkdir -p $(dir $@)
	@share/porovib7.sh $(TOOLS) < $< > $@

$(TESTS): $(B)/tests/%: $(B)/tests/unit/%.o $(LIBPV)
	@mkdir -p $(dir $@)
	$(CC) $(PV_VARIANT_LDFLAGS) $(LDFLAGS) $^ $(PV_LDLIBS) $(LDLIBS) -o $@

$(BENCHES): $(B)/bench/%: $(B)/tests/bench/%.o $(LIBPV)
	@mkdir -p $(dir $@)
	$(CC) $(PV_VARIANT_LDFLAGS) $(LDFLAGS) $^ $(PV_LDLIBS) $(LDLIBS) -o $@

-include $(LIB_OBJ:.o=.d) $(TOOL_OBJ:.o=.d) $(TEST_OBJ:.o=.d) $(BENCH_OBJ:.o=.d)

# The whole suite: release build, then the sanitizer build; one summary line last.
check:
	@$(MAKE) --no-print-directory -s VARIANT=rel tests all
	@$(MAKE) --no-print-directory -s VARIANT=asan tests
	@tests/check.sh build/rel build/asan

check-sanitize:
	@$(MAKE) --no-print-directory -s VARIANT=asan tests
	@tests/check.sh build/asan

bench: all $(BENCHES)
	@BASE='$(BASE)' PAIRS='$(PAIRS)' tests/bench/run.sh $(B)

demo: all
	@$(MAKE) --no-print-directory -f pipelines/demo.mk

paper: all
	@$(MAKE) --no-print-directory -f pipelines/paper.mk

leaky: all
	@$(MAKE) --no-print-directory -f pipelines/leaky.mk

mixed: all
	@$(MAKE) --no-print-directory -f pipelines/mixed.mk

# a layered site's dispersion and critical speed (examples/layered-site; SITE= a preset or a site file)
layered: all
	@$(MAKE) --no-print-directory -C examples/layered-site

# the X2000 at Ledsgard (examples/ledsgard): the reconstructed soft-clay site's critical speed
ledsgard: all
	@$(MAKE) --no-print-directory -C examples/ledsgard

# an assessment over a timetable (examples/assessment; SITES= presets or site files)
assess: all
	@$(MAKE) --no-print-directory -C examples/assessment

# free field, foundation and floor of two buildings (examples/building; SITES=)
building: all
	@$(MAKE) --no-print-directory -C examples/building
# a Monte Carlo of an uncertain layered site with pvstudy (examples/uncertainty; SAMPLES=)
uncertainty: all
	@$(MAKE) --no-print-directory -C examples/uncertainty

# ground vibration from rail roughness (examples/roughness; SITES=, SPEEDS=)
roughness: all
	@$(MAKE) --no-print-directory -C examples/roughness

# a measured record beside a prediction (examples/measured; MEASURED= a record of your own)
measured: all
	@$(MAKE) --no-print-directory -C examples/measured

# the worked studies of examples/ (examples/README.md), each into its out/ (QUICK=1: out-quick/)
examples examples-quick: all
	@for d in examples/*/Makefile; do $(MAKE) --no-print-directory -C $$(dirname $$d) $(if $(filter examples-quick,$@),QUICK=1) || exit 1; done

fuzz:
	@tests/fuzz/run.sh

# the tools, their pages and completions; each file installed is listed in
# the prefix's manifest, which make uninstall removes with what it lists
PV_MANIFEST = $(PREFIX)/share/porovib/install-manifest
install: all
	@share/install.sh "$(DESTDIR)" "$(PV_MANIFEST)" "$(PREFIX)/bin" 755 $(TOOLS)
	@share/install.sh "$(DESTDIR)" "$(PV_MANIFEST)" "$(MANDIR)/man1" 644 $(MAN1)
	@share/install.sh "$(DESTDIR)" "$(PV_MANIFEST)" "$(MANDIR)/man7" 644 $(MAN7)
	@share/install.sh "$(DESTDIR)" "$(PV_MANIFEST)" "$(BASHCOMPDIR)" 644 $(BASHCOMP)

uninstall:
	@share/install.sh --uninstall "$(DESTDIR)" "$(PV_MANIFEST)"

clean:
	rm -rf build bin out
