# Single entry point. Each target installs and builds what is missing first.
.PHONY: build demo test check-asan check-tsan bench clean

build:
	bash scripts/build.sh

demo: build
	bash scripts/demo.sh

test: build
	bash scripts/run_tests.sh

check-asan:
	bash scripts/check_sanitized.sh asan

check-tsan:
	bash scripts/check_sanitized.sh tsan

bench: build
	bash scripts/bench.sh

clean:
	rm -rf build build-asan build-tsan install log
