# Makefile for the generated solvers (written by `eqaudit codegen`; do not edit).
# eqaudit_batch.c (the vector batch kernels) is compiled once per variant with the flags below
# (codegen/simd.py); the x86 variants only on x86-64.  eqaudit_solvers.c alone also builds:
# its batch entry points then take the single-call code.
CC ?= gcc
CFLAGS ?= -std=c99 -O2 -Wall -Wextra -Wpedantic -Werror
BUILD ?= ./build
FLAGS_portable = -O3 -fno-math-errno -fno-trapping-math -ffp-contract=off
FLAGS_avx2 = -O3 -fno-math-errno -fno-trapping-math -ffp-contract=off -mavx2
FLAGS_avx512 = -O3 -fno-math-errno -fno-trapping-math -ffp-contract=off -mavx512f -mprefer-vector-width=512
ifeq ($(shell uname -m),x86_64)
VARIANTS = portable avx2 avx512
else
VARIANTS = portable
endif
BATCH_OBJS = $(VARIANTS:%=$(BUILD)/eqaudit_batch_%.o)

all: $(BUILD)/libeqaudit_solvers.so $(BUILD)/example

$(BUILD)/eqaudit_batch_%.o: eqaudit_batch.c eqaudit_solvers.h
	mkdir -p $(BUILD)
	$(CC) $(CFLAGS) $(FLAGS_$*) -DEQ_ISA_NAME=$* -fPIC -c -o $@ eqaudit_batch.c

$(BUILD)/libeqaudit_solvers.so: eqaudit_solvers.c eqaudit_solvers.h $(BATCH_OBJS)
	mkdir -p $(BUILD)
	$(CC) $(CFLAGS) -fPIC -shared -o $@ eqaudit_solvers.c $(BATCH_OBJS) -lm

$(BUILD)/example: example.c eqaudit_solvers.c eqaudit_solvers.h $(BATCH_OBJS)
	mkdir -p $(BUILD)
	$(CC) $(CFLAGS) -o $@ example.c eqaudit_solvers.c $(BATCH_OBJS) -lm

run: $(BUILD)/example
	$(BUILD)/example

clean:
	rm -rf $(BUILD)

.PHONY: all run clean
