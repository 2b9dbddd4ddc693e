# touchgrasp pipeline: shared settings (docs/pipelines.md).
#
# Every variable here can be set on the command line:
#   make -f Makefile.experiments out/bunny/result.json BIN=/work/build/bin LAUNCH='srun -n1'
# Run folders (out/, results/) are relative to the folder make runs in; the
# data and the tools default to the source tree's (TG_ROOT).

# Folder of the touchgrasp tools.
BIN ?= $(TG_ROOT)/build/bin
# Prefix of every tool invocation, e.g. 'srun -n1' under Slurm, 'nice' or a
# logger. Empty runs the tool directly.
LAUNCH ?=
# Folders of the bundled scenes and of the recorded contact clouds.
SCENES ?= $(TG_ROOT)/data/scenes
RECORDED ?= $(TG_ROOT)/data/recorded
# Roots under which the pattern rules of pipelines/stages.mk apply; a run is
# any folder below one of them (out/bunny/, results/fig5a/d0.40/, ...).
RUN_ROOTS ?= out results
# The gnuplot executable used by the picture tools.
GNUPLOT ?= gnuplot

# Parameters of each stage, as the JSON object its --params file holds (long
# option names without the dashes). The params file of a run is rewritten
# only when this text changes, so a changed value re-runs exactly that stage
# and what depends on it. Set them per run folder with pattern-specific
# variables, e.g.  results/quick/%: EXPLORE_PARAMS = {"steps": 200}
EXPLORE_PARAMS ?= {}
TRIANGULATE_PARAMS ?= {}
FACES_PARAMS ?= {}
GRASPS_PARAMS ?= {}
EXECUTE_PARAMS ?= {}
EVALUATE_PARAMS ?= {}
RENDER_PARAMS ?= {}

# Keep every intermediate file (a pipeline's files are its record) and delete
# a target whose recipe failed half-way (the tools write atomically anyway).
.SECONDARY:
.DELETE_ON_ERROR:
.PHONY: tg-force
tg-force:
