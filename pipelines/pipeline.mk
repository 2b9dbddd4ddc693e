# touchgrasp pipeline: include this one file (docs/pipelines.md).
tg_pipelines := $(dir $(lastword $(MAKEFILE_LIST)))
# The source tree (the folder above pipelines/): default home of the data and
# the tools, so the pipeline also works when make runs in another folder.
TG_ROOT ?= $(abspath $(tg_pipelines)..)
include $(tg_pipelines)config.mk
include $(tg_pipelines)stages.mk
include $(tg_pipelines)pictures.mk
include $(tg_pipelines)sweep.mk
include $(tg_pipelines)view.mk
