# touchgrasp pipeline: one pattern rule per stage (docs/pipelines.md).
#
#   scene.json ─simulate-explore─> contacts.ply + explore-log.json
#   contacts.ply ─triangulate─> surface.ply
#   contacts.ply ─extract-faces─> faces.json ─filter-grasps─> grasps.json
#   scene.json + contacts.ply + grasps.json ─execute-grasp─> result.json
#   contacts.ply + scene.json ─evaluate-cloud─> report.json
#
# The rules are instantiated once per folder in RUN_ROOTS; a run is a folder
# below one of them. Its scene comes from $(SCENES)/<name>.json for
# <root>/<name>/, from $(RECORDED)/<name>/ for <root>/recorded/<name>/ (whose
# contacts are the recorded ones: no simulation), or from an explicit rule
# (the sweeps of Makefile.experiments).

# $(call tg_params_rule,ROOT,FILE,VARIABLE): <run>/FILE holds $(VARIABLE),
# rewritten only when its text changes. The new text goes to a file of this
# shell's own (<FILE>.new.<pid>), because the nested makes of two presets
# that share one exploration check its params at the same time. The recipe
# is marked `+` so that `make -n` compares too and previews exactly what
# would run.
define tg_params_rule
$(1)/%/$(2): tg-force
	+@mkdir -p $$(@D) && new=$$@.new.$$$$$$$$ && printf '%s\n' '$$($(3))' > $$$$new && \
	  if cmp -s $$$$new $$@; then rm -f $$$$new; else mv -f $$$$new $$@; fi
endef

define tg_stage_rules
$(call tg_params_rule,$(1),explore.params.json,EXPLORE_PARAMS)
$(call tg_params_rule,$(1),triangulate.params.json,TRIANGULATE_PARAMS)
$(call tg_params_rule,$(1),faces.params.json,FACES_PARAMS)
$(call tg_params_rule,$(1),grasps.params.json,GRASPS_PARAMS)
$(call tg_params_rule,$(1),execute.params.json,EXECUTE_PARAMS)
$(call tg_params_rule,$(1),evaluate.params.json,EVALUATE_PARAMS)
$(call tg_params_rule,$(1),render.params.json,RENDER_PARAMS)

# Scenes: the bundled ones, rewritten by make-scene (which resolves the paths,
# so the copy works from any folder), and the recorded ones.
$(1)/%/scene.json: $$(SCENES)/%.json
	@mkdir -p $$(@D)
	$$(LAUNCH) $$(BIN)/make-scene --base $$< -o $$@

$(1)/recorded/%/scene.json: $$(RECORDED)/%/scene.json
	@mkdir -p $$(@D)
	$$(LAUNCH) $$(BIN)/make-scene --base $$< -o $$@

# Exploration (the outputs come from one run: a grouped pattern rule).
# contacts-at-steps.ply is the cloud after the fixed budget (`steps`), the
# same as contacts.ply unless an adaptive budget (`max-steps`) went on.
$(1)/%/contacts.ply $(1)/%/explore-log.json $(1)/%/contacts-at-steps.ply: $(1)/%/scene.json $(1)/%/explore.params.json
	$$(LAUNCH) $$(BIN)/simulate-explore $$< -o $(1)/$$*/contacts.ply --log $(1)/$$*/explore-log.json \
	  --output-at-steps $(1)/$$*/contacts-at-steps.ply --params $(1)/$$*/explore.params.json

# A recorded cloud replaces the exploration (the shorter stem wins over the
# rule above, so make never tries to simulate a recorded run).
$(1)/recorded/%/contacts.ply: $$(RECORDED)/%/contacts.ply
	@mkdir -p $$(@D)
	cp $$< $$@

# Planning: only these re-run when a planning parameter changes.
$(1)/%/surface.ply: $(1)/%/contacts.ply $(1)/%/triangulate.params.json
	$$(LAUNCH) $$(BIN)/triangulate $$< -o $$@ --params $(1)/$$*/triangulate.params.json

$(1)/%/faces.json: $(1)/%/contacts.ply $(1)/%/faces.params.json
	$$(LAUNCH) $$(BIN)/extract-faces $$< -o $$@ --params $(1)/$$*/faces.params.json

$(1)/%/grasps.json: $(1)/%/faces.json $(1)/%/grasps.params.json
	$$(LAUNCH) $$(BIN)/filter-grasps $$< -o $$@ --params $(1)/$$*/grasps.params.json

# Execution in physics.
$(1)/%/result.json: $(1)/%/scene.json $(1)/%/contacts.ply $(1)/%/grasps.json $(1)/%/execute.params.json
	$$(LAUNCH) $$(BIN)/execute-grasp $$< $(1)/$$*/contacts.ply $(1)/$$*/grasps.json -o $$@ \
	  --params $(1)/$$*/execute.params.json

# Scoring against the true mesh (which the planning stages never see): the
# scene names the mesh and places it.
$(1)/%/report.json: $(1)/%/contacts.ply $(1)/%/scene.json $(1)/%/evaluate.params.json
	$$(LAUNCH) $$(BIN)/evaluate-cloud $$< -o $$@ --scene $(1)/$$*/scene.json \
	  --params $(1)/$$*/evaluate.params.json

# Everything of one run but its pictures.
$(1)/%/all: $(1)/%/result.json $(1)/%/report.json $(1)/%/surface.ply ;
endef

$(foreach root,$(RUN_ROOTS),$(eval $(call tg_stage_rules,$(root))))
