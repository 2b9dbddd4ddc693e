# touchgrasp pipeline: the pictures of one run (docs/pictures.md), after Fig. 4
# of the paper: (a) the scene during exploration, (b) the final cloud, (c) the
# six best candidate face pairs, (d) the best grasp; and coverage over steps.

define tg_picture_rules
# Fig. 4 (a) from the run it shows: the robot at the end of the run's own
# exploration (the joint angles its explore log records), its contacts and
# the object.
$(1)/%/scene.png: $(1)/%/scene.json $(1)/%/contacts.ply $(1)/%/explore-log.json $(1)/%/render.params.json
	$$(LAUNCH) $$(BIN)/render-scene $$< $(1)/$$*/contacts.ply -o $$@ --explore-log $(1)/$$*/explore-log.json \
	  --gnuplot $$(GNUPLOT) --params $(1)/$$*/render.params.json

$(1)/%/cloud.png: $(1)/%/contacts.ply $(1)/%/render.params.json
	$$(LAUNCH) $$(BIN)/render-cloud $$< -o $$@ --gnuplot $$(GNUPLOT) --params $(1)/$$*/render.params.json

$(1)/%/faces.png: $(1)/%/contacts.ply $(1)/%/faces.json $(1)/%/grasps.json $(1)/%/render.params.json
	$$(LAUNCH) $$(BIN)/render-grasps $$< $(1)/$$*/faces.json $(1)/$$*/grasps.json -o $$@ --show candidates \
	  --gnuplot $$(GNUPLOT) --params $(1)/$$*/render.params.json

$(1)/%/grasp.png: $(1)/%/contacts.ply $(1)/%/faces.json $(1)/%/grasps.json $(1)/%/render.params.json
	$$(LAUNCH) $$(BIN)/render-grasps $$< $(1)/$$*/faces.json $(1)/$$*/grasps.json -o $$@ --show best \
	  --gnuplot $$(GNUPLOT) --params $(1)/$$*/render.params.json

$(1)/%/coverage.png: $(1)/%/report.json
	$$(LAUNCH) $$(BIN)/plot-coverage $$< -o $$@ --label $$(notdir $$*) --gnuplot $$(GNUPLOT)

# The four pictures of Fig. 4 and the coverage plot of one run.
$(1)/%/pictures: $(1)/%/scene.png $(1)/%/cloud.png $(1)/%/faces.png $(1)/%/grasp.png $(1)/%/coverage.png ;
# A recorded run has no exploration to picture.
$(1)/recorded/%/pictures: $(1)/recorded/%/cloud.png $(1)/recorded/%/faces.png $(1)/recorded/%/grasp.png ;
endef

$(foreach root,$(RUN_ROOTS),$(eval $(call tg_picture_rules,$(root))))
