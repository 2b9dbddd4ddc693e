# touchgrasp pipeline: the interactive page of one run (docs/viewer.md).
#
#   make -f Makefile.experiments out/sphere/view.html
#
# The page needs the link poses over time, which the stage rules do not
# record. They come from a second run of the exploration and of the
# execution with --poses, with the run's own params files: the tools are
# deterministic (same inputs and seed, same bytes), and the rule checks it:
# the second exploration's cloud must equal contacts.ply, or the recipe
# fails. The page shows the second execution's result, the one its poses
# belong to (a planner that hits its time bound may differ between runs).

define tg_view_rules
$(1)/%/explore-poses.json: $(1)/%/scene.json $(1)/%/explore.params.json $(1)/%/contacts.ply
	$$(LAUNCH) $$(BIN)/simulate-explore $$< -o $(1)/$$*/view-contacts.ply --params $(1)/$$*/explore.params.json \
	  --poses $$@.new
	cmp -s $(1)/$$*/view-contacts.ply $(1)/$$*/contacts.ply || \
	  { echo "$$@: the exploration did not repeat contacts.ply (not deterministic?)" >&2; rm -f $$@.new; exit 1; }
	rm -f $(1)/$$*/view-contacts.ply && mv -f $$@.new $$@

$(1)/%/view-result.json $(1)/%/execute-poses.json: $(1)/%/scene.json $(1)/%/contacts.ply $(1)/%/grasps.json $(1)/%/execute.params.json
	$$(LAUNCH) $$(BIN)/execute-grasp $$< $(1)/$$*/contacts.ply $(1)/$$*/grasps.json -o $(1)/$$*/view-result.json \
	  --params $(1)/$$*/execute.params.json --poses $(1)/$$*/execute-poses.json

$(1)/%/view.html: $(1)/%/scene.json $(1)/%/contacts.ply $(1)/%/faces.json $(1)/%/grasps.json $(1)/%/view-result.json $(1)/%/explore-poses.json $(1)/%/execute-poses.json
	$$(LAUNCH) $$(BIN)/view-run $$< -o $$@ --contacts $(1)/$$*/contacts.ply --faces $(1)/$$*/faces.json \
	  --grasps $(1)/$$*/grasps.json --result $(1)/$$*/view-result.json \
	  --poses $(1)/$$*/explore-poses.json --poses $(1)/$$*/execute-poses.json

# A recorded run: no exploration to watch, only the execution.
$(1)/recorded/%/view.html: $(1)/recorded/%/scene.json $(1)/recorded/%/contacts.ply $(1)/recorded/%/faces.json $(1)/recorded/%/grasps.json $(1)/recorded/%/view-result.json $(1)/recorded/%/execute-poses.json
	$$(LAUNCH) $$(BIN)/view-run $$< -o $$@ --contacts $(1)/recorded/$$*/contacts.ply --faces $(1)/recorded/$$*/faces.json \
	  --grasps $(1)/recorded/$$*/grasps.json --result $(1)/recorded/$$*/view-result.json \
	  --poses $(1)/recorded/$$*/execute-poses.json
endef

$(foreach root,$(RUN_ROOTS),$(eval $(call tg_view_rules,$(root))))
