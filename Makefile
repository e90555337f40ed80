# The two set-up commands of the README. Both install what is missing and build.
BUILD ?= build
JOBS ?= $(shell nproc)
SEED ?= 1

.PHONY: setup build play test clean

setup:
	@scripts/setup.sh

build: setup
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release >/dev/null
	@cmake --build $(BUILD) -j $(JOBS)

# The main job: the agent plays one seeded game of rooftop and prints its score.
play: build
	@$(BUILD)/star-rt play --game rooftop --seed $(SEED)

# The whole test suite through CTest.
test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

clean:
	rm -rf $(BUILD)
