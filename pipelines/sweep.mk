# touchgrasp pipeline: helpers for sweeps (Makefile.experiments). A sweep is
# a list of run folders, each with its own generated scene, and a manifest
# (runs.tsv) that tells collect-results which folder is which row.

comma := ,
empty :=
space := $(empty) $(empty)
tab := $(empty)	$(empty)

# $(call tg_text_rule,FILE,TEXT): FILE holds TEXT, rewritten only when TEXT
# changes (so a changed sweep setting re-runs only what depends on it).
define tg_text_rule
$(1): TG_TEXT = $(2)
$(1): tg-force
	+@mkdir -p $$(@D) && new=$$@.new.$$$$$$$$ && printf '%b\n' '$$(TG_TEXT)' > $$$$new && \
	  if cmp -s $$$$new $$@; then rm -f $$$$new; else mv -f $$$$new $$@; fi
endef

# The makefile that sweeps re-enter for each run (set by Makefile.experiments).
TG_MAKEFILE ?= $(firstword $(MAKEFILE_LIST))

# $(call tg_run,DIR,BASE_SCENE,MAKE_SCENE_ARGS,EXPLORE_PARAMS,EXECUTE_PARAMS,TARGETS)
# One run folder: its scene is BASE_SCENE changed by make-scene's arguments;
# its exploration and execution get the given params (JSON text; write
# commas as $(comma)).
#
# DIR/status makes the run's TARGETS (file names in DIR) in a nested make and
# records "ok", or "failed" and the first error line: one run of a sweep that
# fails (a diverged simulation, say) is a result of the sweep, not the end of
# it. The status file changes only when the run did something, so the
# sweep's tables are remade only then; a failed run is retried by the next
# make.
define tg_run
$(call tg_text_rule,$(1)/scene.args,$(3))
$(1)/scene.json: $(2) $(1)/scene.args
	@mkdir -p $$(@D)
	$$(LAUNCH) $$(BIN)/make-scene --base $(2) $(3) -o $$@
$(1)/explore.params.json: EXPLORE_PARAMS = $(4)
$(1)/execute.params.json: EXECUTE_PARAMS = $(5)
$(1)/status: tg-force
	+@mkdir -p $(1) && if [ -f $$@ ] && $$(MAKE) -s -q -f $$(TG_MAKEFILE) $(addprefix $(1)/,$(6)) 2> /dev/null; then :; \
	elif $$(MAKE) -f $$(TG_MAKEFILE) $(addprefix $(1)/,$(6)) 2> $(1)/status.log; then \
	  echo ok > $$@.new; mv -f $$@.new $$@; \
	else cat $(1)/status.log >&2; { echo failed; grep -m1 'error' $(1)/status.log || tail -1 $(1)/status.log; } > $$@.new; \
	  if cmp -s $$@.new $$@; then rm -f $$@.new; else mv -f $$@.new $$@; fi; fi
endef

# Execute params of a run: {"seed": S} plus flags (starting with $(comma)).
tg_execute = {"seed": $(1)$(2)}

# $(call tg_manifest,FILE,COLUMNS,ROWS): a tab-separated manifest with the
# header "dir COLUMNS" and one row per word of ROWS, a row being
# dir|value|value... (no spaces inside values).
tg_manifest_text = dir$(tab)$(subst $(space),$(tab),$(strip $(1)))$(subst $(space)\n,\n,$(foreach row,$(2),\n$(subst |,$(tab),$(row))))
define tg_manifest
$(call tg_text_rule,$(1),$(call tg_manifest_text,$(2),$(3)))
endef

# $(call tg_preset_runs,DIR,BASE_SCENE,MAKE_SCENE_ARGS,EXPLORE_PARAMS,SEED,EXECUTE_FLAGS,PRESETS,TARGETS)
# One exploration, executed once per executor preset: DIR/explore/ holds the
# exploration (a run of its own, with its status), DIR/<preset>/ a run whose
# cloud is a copy of it (tg_preset_cloud), planned and executed with {"seed": SEED, "preset":
# "<preset>" EXECUTE_FLAGS} (tg_execute, tg_preset_flag; flags start with
# $(comma)) on affordances that filter-grasps planned with the same preset
# (tg_grasps_preset). A preset's run waits for the
# exploration's status, so parallel presets never simulate it twice.
define tg_preset_runs
$(call tg_run,$(1)/explore,$(2),$(3),$(4),{},contacts.ply explore-log.json contacts-at-steps.ply)
$(foreach p,$(7),$(eval $(call tg_preset_run,$(1),$(p),$(2),$(3),$(4),$(call tg_execute,$(5),$(call tg_preset_flag,$(p))$(6)),$(8))))
endef
define tg_preset_run
$(call tg_run,$(1)/$(2),$(3),$(4),$(5),$(6),$(7))
$(1)/$(2)/grasps.params.json: GRASPS_PARAMS = $(call tg_grasps_preset,$(2))
$(1)/$(2)/status: $(1)/explore/status
$(1)/$(2)/contacts.ply: $(1)/explore/$(call tg_preset_cloud,$(2))
	@mkdir -p $$(@D)
	cp $$< $$@
endef
# The cloud a preset plans on: the default preset's exploration may go on
# past `steps` (the adaptive budget, explore params `max-steps`); every other
# preset (the paper's) gets the cloud after `steps`, its fixed budget.
tg_preset_cloud = $(if $(filter default,$(1)),contacts.ply,contacts-at-steps.ply)
# The "preset" key of a preset's execute params. An executor without
# --preset (before the presets landed) runs what is today's default, so
# "default" is then left out; any other preset is passed on and fails
# loudly rather than run under a wrong name.
# Asked once: the nested makes of the runs inherit the answer (exported).
ifndef TG_HAS_PRESETS
TG_HAS_PRESETS := $(if $(shell "$(BIN)/execute-grasp" --help 2> /dev/null | grep -e --preset),yes,no)
endif
export TG_HAS_PRESETS
tg_preset_flag = $(if $(or $(filter yes,$(TG_HAS_PRESETS)),$(filter-out default,$(1))),$(comma) "preset": "$(1)")
# A preset is the paper's method (or ours) end to end: filter-grasps plans
# with the same preset as the executor runs. The default planner's params stay
# {} so that runs of the default preset keep their files.
tg_grasps_preset = $(if $(filter-out default,$(1)),{"preset": "$(1)"},$(GRASPS_PARAMS))
