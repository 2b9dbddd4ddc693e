# touchgrasp evaluation protocol (docs/evaluation.md): which seeds,
# placements and objects parameters may be tuned on (development) and which
# every reported number comes from (test). Included by Makefile.experiments.
#
#   make -f Makefile.experiments benchmark              the test split (report)
#   make -f Makefile.experiments benchmark SPLIT=dev    the development split (tune),
#                                                       written below results/dev/

SPLIT ?= test
ifeq ($(filter $(SPLIT),test dev),)
$(error SPLIT must be test or dev, got '$(SPLIT)')
endif

# Seeds: development 1-99, test 100-199 (docs/evaluation.md, docs/design.md).
# Seeds from 1000 up are not used by anything.
DEV_SEEDS ?= 1 2 3 4 5 6 7 8 9 10
TEST_SEEDS ?= 100 101 102 103 104 105 106 107 108 109
SPLIT_SEEDS = $(if $(filter dev,$(SPLIT)),$(DEV_SEEDS),$(TEST_SEEDS))

# Placement perturbations name|dx|dy|dz|yaw_deg (m, degrees about the
# vertical axis), written down before any run and never chosen by outcome:
# the test set covers the box of +-2 cm in x and y and +-30 degrees of yaw
# (its centre, the four axis ends and the four corners of the translation
# square with alternating turns); the development set lies in the same box,
# at other values, so no test placement is ever tuned on: d0-d9 inside it,
# d10-d13 near its edges (1.9 cm in one axis, 1.2 cm in the other, 27-28
# degrees), where the test set also reaches (docs/evaluation.md, "Seeds,
# placements and one object's number").
TEST_PERTURBATIONS ?= t0|0|0|0|0 t1|0.02|0|0|30 t2|-0.02|0|0|-30 t3|0|0.02|0|-30 t4|0|-0.02|0|30 \
  t5|0.014|0.014|0|15 t6|-0.014|-0.014|0|-15 t7|0.014|-0.014|0|-15 t8|-0.014|0.014|0|15 t9|0.01|0.005|0|-22
DEV_PERTURBATIONS ?= d0|0.005|0|0|5 d1|-0.015|0.005|0|20 d2|0.015|-0.005|0|-20 d3|0.005|0.015|0|-10 \
  d4|-0.005|-0.015|0|10 d5|0.01|0.01|0|-25 d6|-0.01|-0.01|0|25 d7|0.018|0.008|0|8 d8|-0.008|0.018|0|-8 d9|0|0|0|12 \
  d10|0.019|-0.012|0|27 d11|-0.019|0.012|0|-27 d12|0.012|0.019|0|28 d13|-0.012|-0.019|0|-28
SPLIT_PERTURBATIONS = $(if $(filter dev,$(SPLIT)),$(DEV_PERTURBATIONS),$(TEST_PERTURBATIONS))

# Objects (docs/objects.md): scene names below data/scenes. The objects
# list, when present, sets YCB_OBJECTS, DEV_OBJECTS and PAPER_OBJECTS.
-include $(dir $(lastword $(MAKEFILE_LIST)))objects.mk
PAPER_OBJECTS ?= sphere receiver bunny
YCB_OBJECTS ?=
DEV_OBJECTS ?=

# Results of the development split never mix with the reported ones.
RESULTS ?= $(if $(filter dev,$(SPLIT)),results/dev,results)

# $(call tg_check_seeds,SEEDS): stops make for a seed outside 1-199.
tg_seeds_allowed := $(shell seq 1 199)
tg_check_seeds = $(if $(filter-out $(tg_seeds_allowed),$(1)),$(error seeds must lie in 1-99 (development) or 100-199 (test), got: $(filter-out $(tg_seeds_allowed),$(1))))
