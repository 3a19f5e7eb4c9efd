/*
 * QEMU TCG plugin (plugin API version 1, QEMU 7.2) for bench/bench_cortex_m4.py: counts the
 * guest instructions executed, their bytes, and a cost-model cycle estimate (a per-address weight
 * read from a file), and prints the three running totals each time the instruction at the
 * address `mark` executes (the entry of symrep_test_mark, which brackets each call):
 *   MARK <instructions> <weighted cycles> <bytes>
 * Arguments: mark=<hex address>, weights=<file of "hex-address weight" lines> (default weight 1).
 * Load with: qemu-system-arm -plugin ./plugin.so,mark=0x244,weights=w.txt -d plugin ...
 *
 * Debian ships no qemu-plugin.h, so the few API declarations used are written out here (they
 * are the documented plugin API of QEMU 7.2).
 */
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef uint64_t qemu_plugin_id_t;
struct qemu_plugin_tb;
struct qemu_plugin_insn;
enum qemu_plugin_cb_flags { QEMU_PLUGIN_CB_NO_REGS };
enum qemu_plugin_op { QEMU_PLUGIN_INLINE_ADD_U64 };
typedef void (*qemu_plugin_vcpu_tb_trans_cb_t)(qemu_plugin_id_t id, struct qemu_plugin_tb *tb);
typedef void (*qemu_plugin_vcpu_udata_cb_t)(unsigned int vcpu_index, void *userdata);

void qemu_plugin_register_vcpu_tb_trans_cb(qemu_plugin_id_t id, qemu_plugin_vcpu_tb_trans_cb_t cb);
void qemu_plugin_register_vcpu_insn_exec_cb(struct qemu_plugin_insn *insn, qemu_plugin_vcpu_udata_cb_t cb,
                                            enum qemu_plugin_cb_flags flags, void *userdata);
void qemu_plugin_register_vcpu_insn_exec_inline(struct qemu_plugin_insn *insn, enum qemu_plugin_op op,
                                                void *ptr, uint64_t imm);
size_t qemu_plugin_tb_n_insns(const struct qemu_plugin_tb *tb);
struct qemu_plugin_insn *qemu_plugin_tb_get_insn(const struct qemu_plugin_tb *tb, size_t idx);
uint64_t qemu_plugin_insn_vaddr(const struct qemu_plugin_insn *insn);
size_t qemu_plugin_insn_size(const struct qemu_plugin_insn *insn);
void qemu_plugin_outs(const char *string);

__attribute__((visibility("default"))) int qemu_plugin_version = 1;

#define CODE_LIMIT (4u << 20)   /* code region of mps2-an386 covered by the weight table */

static uint64_t instructions, cycles, bytes;
static uint64_t mark_address = UINT64_MAX;
static unsigned char *weight;   /* weight[address / 2], 0 = default 1 */

static void on_mark(unsigned int vcpu_index, void *userdata)
{
    char line[96];
    (void)vcpu_index;
    (void)userdata;
    snprintf(line, sizeof line, "MARK %" PRIu64 " %" PRIu64 " %" PRIu64 "\n", instructions, cycles, bytes);
    qemu_plugin_outs(line);
}

static void on_translate(qemu_plugin_id_t id, struct qemu_plugin_tb *tb)
{
    size_t n = qemu_plugin_tb_n_insns(tb);
    size_t i;
    (void)id;
    for (i = 0; i < n; ++i) {
        struct qemu_plugin_insn *insn = qemu_plugin_tb_get_insn(tb, i);
        uint64_t address = qemu_plugin_insn_vaddr(insn);
        uint64_t w = 1;
        if (address < CODE_LIMIT && weight[address / 2] != 0) {
            w = weight[address / 2];
        }
        if (address == mark_address) {
            qemu_plugin_register_vcpu_insn_exec_cb(insn, on_mark, QEMU_PLUGIN_CB_NO_REGS, NULL);
        }
        qemu_plugin_register_vcpu_insn_exec_inline(insn, QEMU_PLUGIN_INLINE_ADD_U64, &instructions, 1);
        qemu_plugin_register_vcpu_insn_exec_inline(insn, QEMU_PLUGIN_INLINE_ADD_U64, &cycles, w);
        qemu_plugin_register_vcpu_insn_exec_inline(insn, QEMU_PLUGIN_INLINE_ADD_U64, &bytes,
                                                   qemu_plugin_insn_size(insn));
    }
}

static int read_weights(const char *path)
{
    FILE *file = fopen(path, "r");
    unsigned long address, w;
    if (file == NULL) {
        return -1;
    }
    while (fscanf(file, "%lx %lu", &address, &w) == 2) {
        if (address < CODE_LIMIT && w > 0 && w < 256) {
            weight[address / 2] = (unsigned char)w;
        }
    }
    fclose(file);
    return 0;
}

__attribute__((visibility("default")))
int qemu_plugin_install(qemu_plugin_id_t id, const void *info, int argc, char **argv)
{
    int i;
    (void)info;
    weight = calloc(CODE_LIMIT / 2, 1);
    if (weight == NULL) {
        return -1;
    }
    for (i = 0; i < argc; ++i) {
        if (strncmp(argv[i], "mark=", 5) == 0) {
            mark_address = strtoull(argv[i] + 5, NULL, 16);
        } else if (strncmp(argv[i], "weights=", 8) == 0) {
            if (read_weights(argv[i] + 8) != 0) {
                return -1;
            }
        }
    }
    qemu_plugin_register_vcpu_tb_trans_cb(id, on_translate);
    return 0;
}
