# Set-up and everyday commands. `make demo` and `make test` work on a fresh Debian 12 machine.
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release
FUZZ_SECONDS ?= 60
DIFF_PROGRAMS ?= 50000

.PHONY: deps configure build python demo test bench fuzz format clean

deps:
	@scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD) $(CMAKE_FLAGS) > /dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

demo: build
	$(BUILD)/i2a demo --out out/demo

# the Python package in $(BUILD)/python/instruct2act (PYTHONPATH=$(BUILD)/python)
python: build
	@cmake --build $(BUILD) -j $(JOBS) --target i2a_python

test: python
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

bench: build
	$(BUILD)/i2a_benchmarks

fuzz: deps
	@cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ -DI2A_FUZZ=ON > /dev/null
	@cmake --build build-fuzz -j $(JOBS) --target i2a_script_fuzz
	mkdir -p build-fuzz/corpus build-fuzz/artifacts
	build-fuzz/i2a_script_fuzz -max_total_time=$(FUZZ_SECONDS) -max_len=4096 -timeout=10 \
	  -dict=src/i2a/script/script_fuzz.dict -artifact_prefix=build-fuzz/artifacts/ \
	  build-fuzz/corpus tests/programs/fuzz_seeds
	@cmake --build build-fuzz -j $(JOBS) --target i2a_web_fuzz
	mkdir -p build-fuzz/web_corpus
	build-fuzz/i2a_web_fuzz -max_total_time=$(FUZZ_SECONDS) -max_len=4096 -timeout=10 \
	  -dict=src/i2a/web/requests_fuzz.dict -artifact_prefix=build-fuzz/artifacts/web- \
	  build-fuzz/web_corpus tests/web_fuzz_seeds
	@# the interpreter against CPython: DIFF_PROGRAMS generated programs (a new seed each run,
	@# printed) and the whole corpus just grown
	@cmake -S . -B $(BUILD) $(CMAKE_FLAGS) > /dev/null
	@cmake --build $(BUILD) -j $(JOBS) --target i2a_differential_tests
	I2A_DIFF_SEED=$$(date +%s) I2A_DIFF_COUNT=$(DIFF_PROGRAMS) I2A_DIFF_CORPUS_LIMIT=-1 \
	  $(BUILD)/tests/i2a_differential_tests

format:
	clang-format -i $$(git ls-files 'src/*.cc' 'src/*.h' 'tests/*.cc')

clean:
	rm -rf $(BUILD) build-fuzz
