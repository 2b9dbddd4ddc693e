# Object lists for the experiments (docs/objects.md), as scene names relative
# to data/scenes (data/scenes/NAME.json). Included by Makefile.experiments.
#
# Development (tune here): the development shapes. Test (report here, never
# tune): the held-out shapes and the YCB scans. The paper's objects are
# reported as before. Seeds follow the house rule: development 1-99, test
# 100-199; the shapes' own seeds (the number in their name) follow it too.

# kind-seed names of the procedural shapes (make-shape KIND --seed SEED),
# made by scripts/make-dev-objects.sh.
DEV_SHAPES := superquadric-1 superquadric-2 superquadric-3 superquadric-4 superquadric-5 \
              ellipsoid-1 ellipsoid-2 rounded-box-1 rounded-box-2 rounded-box-3 \
              cylinder-1 cylinder-2 cylinder-3 prism-1 prism-2 cone-1 truncated-cone-1 \
              capsule-1 bottle-1 bottle-2 torus-1 l-shape-1 t-shape-1 u-shape-1
TEST_SHAPES := superquadric-101 rounded-box-101 bottle-101 truncated-cone-101 t-shape-101 torus-101

YCB_OBJECTS := ycb/tomato_soup_can ycb/foam_brick ycb/mustard_bottle ycb/banana ycb/cracker_box
DEV_OBJECTS := $(addprefix dev/,$(DEV_SHAPES))
TEST_OBJECTS := $(addprefix test/,$(TEST_SHAPES)) $(YCB_OBJECTS)
PAPER_OBJECTS := sphere receiver bunny

print-%:
	@echo $($*)
