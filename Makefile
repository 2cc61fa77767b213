# Single entry point. Each target installs and builds what is missing first.
.PHONY: build demo test bench clean

build:
	bash scripts/build.sh

demo: build
	bash scripts/demo.sh

test: build
	bash scripts/run_tests.sh

bench: build
	bash scripts/bench.sh

clean:
	rm -rf build install log
