# Makefile for the generated solvers (written by `eqaudit codegen`; do not edit).
CC ?= gcc
CFLAGS ?= -std=c99 -O2 -Wall -Wextra -Wpedantic -Werror
BUILD ?= ./build

all: $(BUILD)/libeqaudit_solvers.so $(BUILD)/example

$(BUILD)/libeqaudit_solvers.so: eqaudit_solvers.c eqaudit_solvers.h
	mkdir -p $(BUILD)
	$(CC) $(CFLAGS) -fPIC -shared -o $@ eqaudit_solvers.c -lm

$(BUILD)/example: example.c eqaudit_solvers.c eqaudit_solvers.h
	mkdir -p $(BUILD)
	$(CC) $(CFLAGS) -o $@ example.c eqaudit_solvers.c -lm

run: $(BUILD)/example
	$(BUILD)/example

clean:
	rm -rf $(BUILD)

.PHONY: all run clean
