# Two commands for a new user: `make run` and `make test`.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
EGL    := libegl1 libegl-mesa0 libgl1-mesa-dri

.PHONY: run test test-blender blender-addon bench peers images system validator browser viewer clean

$(BIN)/clothsim: pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade pip
	$(BIN)/pip install --quiet -e '.[test]'
	touch $@

# Headless OpenGL for the previews: Mesa's EGL, installed where we may (root on Debian); without it
# previews fall back to matplotlib.
system:
	@if ! ldconfig -p 2>/dev/null | grep -q libEGL_mesa && [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null; then \
		apt-get install -y -qq $(EGL) >/dev/null || echo "could not install $(EGL): previews will use matplotlib"; fi

# The Khronos glTF validator (npm) that the export tests run on every .glb.
validator:
	@if command -v npm >/dev/null && [ ! -d tests/js/node_modules/gltf-validator ]; then \
		npm ci --prefix tests/js --silent --no-audit --no-fund || echo "could not install gltf-validator"; fi

# Debian's Chromium, which the viewer's tests drive through Playwright (never a browser download).
browser:
	@if ! command -v chromium >/dev/null && [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null; then \
		apt-get install -y -qq chromium >/dev/null || echo "could not install chromium: the viewer's browser tests will skip"; fi

# The viewer's page: three.js and uPlot from npm, bundled into src/clothsim/view/static/ (shipped built).
viewer/node_modules: viewer/package-lock.json
	@if command -v npm >/dev/null; then npm ci --prefix viewer --silent --no-audit --no-fund && touch $@ \
		|| echo "could not install the viewer's build tools"; fi

viewer: viewer/node_modules
	npm run --prefix viewer --silent build

# The Blender add-on as an extension zip (Blender 4.2+), with the tomli_w wheel its manifest names.
ADDON_WHEEL := tomli_w==1.2.0
dist/clothsim_blender.zip: $(wildcard blender/clothsim_blender/*) scripts/build_blender_addon.py $(BIN)/clothsim
	$(BIN)/pip download --quiet --no-deps --only-binary=:all: --dest build/blender-wheels $(ADDON_WHEEL)
	$(BIN)/python scripts/build_blender_addon.py build/blender-wheels $@

blender-addon: dist/clothsim_blender.zip

# Blender as a Python module, in its own environment: bpy pins its own numpy.
BLENDER_VENV := .venv-blender
$(BLENDER_VENV)/bin/pytest:
	test -x $(BLENDER_VENV)/bin/python || $(PYTHON) -m venv $(BLENDER_VENV)
	$(BLENDER_VENV)/bin/pip install --quiet 'bpy==5.0.1' 'pytest>=8.0'
	touch $@

run: $(BIN)/clothsim system
	$(BIN)/clothsim run

test: $(BIN)/clothsim system validator browser viewer/node_modules
	$(BIN)/python -m pytest

# The add-on installed into real Blender (bpy), baking with this checkout's clothsim.
test-blender: $(BIN)/clothsim dist/clothsim_blender.zip $(BLENDER_VENV)/bin/pytest
	CLOTHSIM_PYTHON=$(abspath $(BIN)/python) $(BLENDER_VENV)/bin/python -m pytest blender/tests

bench: $(BIN)/clothsim system
	$(BIN)/python benchmarks/step.py
	$(BIN)/python benchmarks/floor.py
	$(BIN)/python benchmarks/realtime.py
	$(BIN)/python benchmarks/scaling.py
	$(BIN)/python benchmarks/outputs.py
	$(BIN)/python benchmarks/continuum.py
	$(BIN)/python benchmarks/collision.py
	$(BIN)/python benchmarks/bookkeeping.py
	$(BIN)/python benchmarks/linear_solve.py
	$(BIN)/python benchmarks/viewer.py
	$(BIN)/python benchmarks/sweep.py
	$(BIN)/python benchmarks/moving_mesh.py

# clothsim against Warp, Newton, Taichi, pypbd and NumPy on one scene (their own environment): benchmarks/RESULTS.md
peers: $(BIN)/clothsim
	$(BIN)/python benchmarks/peers/run.py

images: $(BIN)/clothsim system
	$(BIN)/python scripts/render_readme_images.py
	$(BIN)/python scripts/viewer_screenshot.py

clean:
	rm -rf out .pytest_cache dist build/blender-wheels
