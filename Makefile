# aems — plain Makefile. `make run` runs the main job on the built-in default case;
# `make check` runs the whole test suite. Both first install missing Debian packages.
CC      ?= cc
PREFIX  ?= /usr/local
DESTDIR ?=
BUILD   ?= build
OPT     ?= -O2 -g
VERSION := $(shell sed -n 's/^#define AEMS_VERSION_STRING "\(.*\)"/\1/p' include/aems/version.h)

XML_CFLAGS := $(shell pkg-config --cflags libxml-2.0 2>/dev/null || echo -I/usr/include/libxml2)
XML_LIBS   := $(shell pkg-config --libs libxml-2.0 2>/dev/null || echo -lxml2)

# Include paths are scoped: a source file sees the public headers (include/), the private
# headers of its own stage folder and the shared src/util/ ones, nothing else (issue 11).
CPPFLAGS += -Iinclude -Isrc/util $(XML_CFLAGS) -D_POSIX_C_SOURCE=200809L
CFLAGS   += -std=c17 -Wall -Wextra $(OPT) -pthread $(SAN)
LDFLAGS  += -pthread $(SAN)
LIBS     := -lsundials_cvode -lsundials_nvecserial -lcjson $(XML_LIBS) -lm
TEST_LIBS := -lcmocka

# The library holds every stage: a folder per stage under src/ (docs/architecture.md), all of
# it except the command-line front end src/cli/.
STAGES    := util design lms sweep column fe verify report pipeline
STAGES    += $(filter-out $(STAGES) cli,$(notdir $(patsubst %/,%,$(sort $(dir $(wildcard src/*/*.c))))))
LIB_SRC   := $(sort $(foreach s,$(STAGES),$(wildcard src/$(s)/*.c)))
CLI_SRC   := $(sort $(wildcard src/cli/*.c))
EMBED_IN  := $(sort $(shell find schema templates meshes -type f 2>/dev/null))
TEST_SRC  := $(sort $(wildcard tests/test_*.c))
TEST_AUX  := $(sort $(filter-out tests/test_%.c,$(wildcard tests/*.c)))
BENCH_SRC := $(sort $(wildcard bench/bench_*.c))

LIB_OBJ   := $(LIB_SRC:%.c=$(BUILD)/%.o) $(BUILD)/gen/embedded_data.o
CLI_OBJ   := $(CLI_SRC:%.c=$(BUILD)/%.o)
TEST_AUX_OBJ := $(TEST_AUX:%.c=$(BUILD)/%.o)
TEST_BIN  := $(TEST_SRC:tests/%.c=$(BUILD)/tests/%)
BENCH_BIN := $(BENCH_SRC:bench/%.c=$(BUILD)/bench/%)
LIBAEMS   := $(BUILD)/libaems.a
# The same objects with every symbol global, for the unit tests and benchmarks that test a
# stage's internals (lms_internal.h, svg_plot.h, ...); libaems.a exports only aems_ symbols.
LIBINT    := $(BUILD)/libaems-internal.a
# Unit tests and benchmarks may include any stage's private headers.
TEST_CPPFLAGS := $(foreach s,$(STAGES),-Isrc/$(s))
AEMS      := $(BUILD)/aems

.SECONDARY:
.PHONY: all deps run check tests bench install clean check-sanitize
all: $(AEMS) $(LIBAEMS)

deps:
	@sh tools/deps.sh

# The main job: the paper's validation case end to end (see README.md).
run: deps
	@$(MAKE) --no-print-directory all
	./$(AEMS) run -o aems-out

# The whole test suite; tests/run.sh prints one closing line "N passed, N failed".
check: deps
	@$(MAKE) --no-print-directory all tests
	@AEMS=$(AEMS) BUILD=$(BUILD) sh tests/run.sh

tests: $(TEST_BIN)
bench: $(BENCH_BIN)

# The test suite built with AddressSanitizer and UndefinedBehaviorSanitizer (and float-cast
# overflow, which gcc's "undefined" leaves out), failing on any report, also one from an
# `aems` run inside a test script that expected a non-zero exit anyway: every report goes to
# a log under build-san/sanlog/ and any log there fails the target. Built with clang by
# default: gcc's UBSan ignores log_path when combined with ASan (docs/reliability.md).
SAN_CC    ?= clang
SAN_FLAGS := -fsanitize=address,undefined,float-cast-overflow -fno-omit-frame-pointer \
  -fno-sanitize-recover=all
SAN_LOG   := $(CURDIR)/build-san/sanlog
SAN_COMMON := log_path=$(SAN_LOG)/san:exitcode=86
check-sanitize: deps
	@f="$(SAN_CC) $(SAN_FLAGS)"; [ "$$(cat build-san/.flags 2>/dev/null)" = "$$f" ] || \
	  { rm -rf build-san && mkdir -p build-san && echo "$$f" > build-san/.flags; }
	@$(MAKE) --no-print-directory BUILD=build-san CC=$(SAN_CC) OPT="-O1 -g" SAN="$(SAN_FLAGS)" \
	  all tests
	@rm -rf $(SAN_LOG) && mkdir -p $(SAN_LOG)
	@ASAN_OPTIONS=$(SAN_COMMON):detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1 \
	  UBSAN_OPTIONS=$(SAN_COMMON):print_stacktrace=1:halt_on_error=1 LSAN_OPTIONS=$(SAN_COMMON) \
	  AEMS_SANITIZE=1 AEMS=build-san/aems BUILD=build-san sh tests/run.sh; \
	  rc=$$?; if [ -n "$$(ls -A $(SAN_LOG))" ]; then cat $(SAN_LOG)/*; \
	  echo "check-sanitize: FAILED: sanitizer reports in build-san/sanlog/ (above)"; exit 1; fi; \
	  exit $$rc

# Fuzz the design-file loader and the template engine with libFuzzer (Debian clang 14 and
# libclang-rt-14-dev) for FUZZ_SECONDS each; fails on any crash, leak or sanitizer report.
# Seeds: fuzz/corpus/NAME/ (read only); new inputs: build-fuzz/corpus/NAME/ (see fuzz/run.sh).
FUZZ_SECONDS ?= 60
FUZZ_CC      ?= clang
FUZZ_SRC  := $(sort $(wildcard fuzz/fuzz_*.c))
FUZZ_BIN  := $(FUZZ_SRC:fuzz/%.c=build-fuzz/fuzz/%)
FUZZ_SAN  := -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all \
  -fno-omit-frame-pointer
.PHONY: fuzz fuzz-build fuzz-clean
fuzz: deps
	@$(MAKE) --no-print-directory fuzz-build
	@FUZZ_SECONDS=$(FUZZ_SECONDS) sh fuzz/run.sh $(FUZZ_BIN)

fuzz-build:
	@f="$(FUZZ_CC) -O2 $(FUZZ_SAN)"; [ "$$(cat build-fuzz/.flags 2>/dev/null)" = "$$f" ] || \
	  { rm -rf build-fuzz/*.a build-fuzz/src build-fuzz/gen build-fuzz/fuzz && mkdir -p build-fuzz \
	    && echo "$$f" > build-fuzz/.flags; }
	@$(MAKE) --no-print-directory BUILD=build-fuzz CC=$(FUZZ_CC) OPT="-O2 -g" \
	  SAN="$(FUZZ_SAN) -fsanitize=fuzzer-no-link" build-fuzz/libaems-internal.a $(FUZZ_BIN)

build-fuzz/fuzz/%: build-fuzz/fuzz/%.o build-fuzz/libaems-internal.a
	$(FUZZ_CC) $(FUZZ_SAN) -fsanitize=fuzzer -pthread -o $@ $< build-fuzz/libaems-internal.a $(LIBS)

$(BUILD)/src/%.o: src/%.c
	@mkdir -p $(dir $@)
	$(CC) -I$(dir $<) $(CPPFLAGS) $(CFLAGS) -MMD -MP -c $< -o $@

# The stages whose code runs for every sweep point (the LMS run, its filters, the crush
# tuning's solve) are built at -O3 unless OPT is given: 11 % fewer instructions a sweep point
# in both tunings, ~5-10 % less CPU time, and every result bit for bit as at -O2 (ISO C
# mode: no contraction into FMAs, no reassociation; checked with %a dumps of whole sweeps;
# docs/crush-model.md "Speed"). The other stages stay at -O2 (-O3 only adds gcc's
# maybe-uninitialized false alarms there).
HOT_STAGES := lms sweep crush column pulse
ifeq ($(origin OPT),file)
$(foreach s,$(HOT_STAGES),$(BUILD)/src/$(s)/%.o): OPT = -O3 -g
endif

$(BUILD)/%.o: %.c
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) $(TEST_CPPFLAGS) $(CFLAGS) -MMD -MP -c $< -o $@

$(BUILD)/gen/embedded_data.c: tools/embed.sh $(EMBED_IN)
	@mkdir -p $(dir $@)
	sh tools/embed.sh $@ $(EMBED_IN)

$(BUILD)/gen/embedded_data.o: $(BUILD)/gen/embedded_data.c
	$(CC) $(CPPFLAGS) $(CFLAGS) -c $< -o $@

$(LIBINT): $(LIB_OBJ)
	@rm -f $@
	ar rcs $@ $^

# One relocatable object of the whole library in which only the aems_ symbols stay global
# (the stages' shared internals such as fe_fmt_real become local), archived as libaems.a.
$(LIBAEMS): $(LIB_OBJ)
	@rm -f $@ $(BUILD)/libaems-all.o
	$(LD) -r -o $(BUILD)/libaems-all.o $^
	objcopy --wildcard --keep-global-symbol='aems_*' $(BUILD)/libaems-all.o
	ar rcs $@ $(BUILD)/libaems-all.o

$(AEMS): $(CLI_OBJ) $(LIBAEMS)
	$(CC) $(LDFLAGS) -o $@ $(CLI_OBJ) $(LIBAEMS) $(LIBS)

$(BUILD)/tests/%: $(BUILD)/tests/%.o $(TEST_AUX_OBJ) $(LIBINT)
	$(CC) $(LDFLAGS) -o $@ $< $(TEST_AUX_OBJ) $(LIBINT) $(LIBS) $(TEST_LIBS)

$(BUILD)/bench/%: $(BUILD)/bench/%.o $(TEST_AUX_OBJ) $(LIBINT)
	$(CC) $(LDFLAGS) -o $@ $< $(TEST_AUX_OBJ) $(LIBINT) $(LIBS)

install: all
	install -d $(DESTDIR)$(PREFIX)/bin $(DESTDIR)$(PREFIX)/lib/pkgconfig \
	  $(DESTDIR)$(PREFIX)/include/aems $(DESTDIR)$(PREFIX)/share/aems \
	  $(DESTDIR)$(PREFIX)/share/man/man1
	install -m 755 $(AEMS) $(DESTDIR)$(PREFIX)/bin/aems
	@# the man page from the binary's own --help texts (tools/aems-man.sh, tests/t_man.sh)
	sh tools/aems-man.sh $(AEMS) > $(DESTDIR)$(PREFIX)/share/man/man1/aems.1
	install -m 644 $(LIBAEMS) $(DESTDIR)$(PREFIX)/lib/libaems.a
	install -m 644 include/aems/*.h $(DESTDIR)$(PREFIX)/include/aems/
	cp -R templates meshes schema $(DESTDIR)$(PREFIX)/share/aems/
	sed -e 's|@PREFIX@|$(PREFIX)|g' -e 's|@VERSION@|$(VERSION)|g' \
	  -e 's|@XML_LIBS@|$(XML_LIBS)|g' tools/aems.pc.in > $(DESTDIR)$(PREFIX)/lib/pkgconfig/aems.pc

clean:
	rm -rf build build-san
	@# build-fuzz: objects and binaries; the grown corpora and the execution log stay
	@# (`make fuzz-clean` removes them too)
	@[ ! -d build-fuzz ] || find build-fuzz -mindepth 1 -maxdepth 1 ! -name corpus \
	  ! -name fuzz-log.tsv -exec rm -rf {} +

fuzz-clean:
	rm -rf build-fuzz

-include $(shell find $(BUILD) -name '*.d' 2>/dev/null)
