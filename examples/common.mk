# What every study's Makefile shares. A study's Makefile starts with
#
#   HERE := $(abspath $(dir $(lastword $(MAKEFILE_LIST))))
#   include $(HERE)/../common.mk
#
# so it runs the same from anywhere: `make -C examples/fig5`,
# `make -f examples/fig5/Makefile` or `cd examples/fig5 && make`.
#
#   QUICK=1   low resolution (the study's quick.par and quick lists): seconds,
#             into out-quick/ so that it never mixes with the full results
#   OUT=dir   where the results go (default: the study's out/ or out-quick/)
#   BIN=dir   the tools (default: bin/ at the top of the repository)
#
# Every target is written to a temporary name and renamed when complete; a
# pipeline fails when any of its commands does (.DELETE_ON_ERROR, pipefail).
EXAMPLES := $(abspath $(dir $(lastword $(MAKEFILE_LIST))))
BIN ?= $(abspath $(EXAMPLES)/../bin)
THREADS ?= 2
QUICK ?=
# Q is "1" in a quick run (QUICK=1, y or yes), empty otherwise.
Q := $(if $(filter 1 y yes,$(QUICK)),1)
OUT ?= $(HERE)/$(if $(Q),out-quick,out)
SHELL := /bin/bash
.SHELLFLAGS := -o pipefail -ec
.DELETE_ON_ERROR:
.PHONY: all quick clean
.DEFAULT_GOAL := all

# pick FULL,QUICK: the first word list in a full run, the second in a quick one
pick = $(if $(Q),$(2),$(1))
# the pvkernel words of the resolution: par=quick.par after the study's own
# par files, so that its words override theirs
QPAR = $(if $(Q),par=$(HERE)/quick.par)

quick:
	@$(MAKE) --no-print-directory -f $(HERE)/Makefile QUICK=1

clean:
	rm -rf $(HERE)/out $(HERE)/out-quick

# waves_cmd SOIL-WORDS: the soil's wave speeds (V_s and the drained and
# undrained Rayleigh speeds, waves.awk) from its parameters as pvkernel reads
# them: a two-q run gives the soil's metadata.
waves_cmd = $(BIN)/pvkernel $(1) speed=100km/h nq=2 modes=1 accuracy=1 hydraulic=permeable threads=1 | \
    $(BIN)/pvinfo stats=n | awk -F= -f $(EXAMPLES)/waves.awk
