/* Plain driver for fuzz/harness.c where libFuzzer is not available (gcc):
 *   driver RUNS [SEED_FILE ...]
 * with RUNS = 0 replays each file once, exactly (a crash file, like libFuzzer given files);
 * otherwise feeds RUNS inputs to LLVMFuzzerTestOneInput: random bytes of random length, grid-decoded
 * inputs (byte 0 odd), and, when seed files are given (raw inputs, e.g. fuzz/corpus/<target>/),
 * copies of them with a few bytes or doubles mutated.  Deterministic (a fixed xorshift seed, changed
 * by the environment variable EQ_FUZZ_SEED=<integer>).  The harness prints its oracle summary at exit.
 * The harness aborts on a violated contract, so a clean exit means every input passed. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerInitialize(int *argc, char ***argv);
const char *eq_fuzz_target_name(void);

#define MAX_SIZE 512
#define MAX_SEEDS 64

extern void (*eq_fuzz_on_fail)(void);
static uint8_t buf[MAX_SIZE];
static size_t size;

/* Writes the failing input to crash-driver-<target> (raw bytes, replayable by libFuzzer). */
static void dump(void)
{
    char name[128];
    FILE *f;
    snprintf(name, sizeof name, "crash-driver-%s", eq_fuzz_target_name());
    f = fopen(name, "wb");
    if (f) { fwrite(buf, 1, size, f); fclose(f); fprintf(stderr, "input written to %s\n", name); }
}

static uint64_t state = 0x9E3779B97F4A7C15ull;
static uint64_t next(void)
{
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return state;
}

int main(int argc, char **argv)
{
    static uint8_t seeds[MAX_SEEDS][MAX_SIZE];
    size_t seed_size[MAX_SEEDS];
    int n_seeds = 0, i;
    long runs = argc > 1 ? atol(argv[1]) : 100000, r;
    eq_fuzz_on_fail = dump;
    LLVMFuzzerInitialize(&argc, &argv);
    if (getenv("EQ_FUZZ_SEED")) /* another deterministic stream */
        state ^= (uint64_t)strtoull(getenv("EQ_FUZZ_SEED"), 0, 10) * 0xD1B54A32D192ED03ull;
    for (i = 2; i < argc && n_seeds < MAX_SEEDS; ++i) {
        FILE *f = fopen(argv[i], "rb");
        if (!f) { perror(argv[i]); return 2; }
        seed_size[n_seeds] = fread(seeds[n_seeds], 1, MAX_SIZE, f);
        fclose(f);
        ++n_seeds;
    }
    if (runs == 0) {
        for (i = 0; i < n_seeds; ++i) {
            memcpy(buf, seeds[i], seed_size[i]);
            size = seed_size[i];
            LLVMFuzzerTestOneInput(buf, size);
        }
        printf("%s: %d files replayed, no contract violated\n", eq_fuzz_target_name(), n_seeds);
        return 0;
    }
    for (r = 0; r < runs; ++r) {
        size_t k;
        int kind = (int)(next() % (n_seeds ? 4 : 2));
        if (kind < 2) {               /* random bytes; kind 1: grid decoding */
            size = (size_t)(next() % MAX_SIZE);
            for (k = 0; k < size; ++k) buf[k] = (uint8_t)next();
            if (size) buf[0] = (uint8_t)((buf[0] & ~1u) | (unsigned)kind);
        } else {                      /* a seed with a few mutations */
            int s = (int)(next() % (uint64_t)n_seeds), m, nm = 1 + (int)(next() % 4);
            size = seed_size[s];
            memcpy(buf, seeds[s], size);
            for (m = 0; m < nm && size > 2; ++m) {
                size_t at = 2 + (size_t)(next() % (size - 2));
                if (kind == 2) buf[at] ^= (uint8_t)(1u << (next() % 8));   /* one bit */
                else buf[at] = (uint8_t)next();                               /* one byte */
            }
        }
        LLVMFuzzerTestOneInput(buf, size);
    }
    printf("%s: %ld inputs, no contract violated\n", eq_fuzz_target_name(), runs);
    return 0;
}
