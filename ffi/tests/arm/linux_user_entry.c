/*
 * The entry point and output of location_app.c when it runs under qemu-arm
 * (user mode, which emulates the Linux system calls of a 32-bit ARM process):
 * _start calls main and exits with its status; text goes to stdout. Firmware
 * has its own startup code and output; this file is the only part of the test
 * program that is not firmware-like. The ELF loader maps .data and zeroes
 * .bss, so there is nothing else to initialise.
 */
#include <stddef.h>
#include <string.h>

int main(void);

static long linux_syscall3(long number, long a, long b, long c) {
    register long r0 __asm__("r0") = a;
    register long r1 __asm__("r1") = b;
    register long r2 __asm__("r2") = c;
    register long r7 __asm__("r7") = number;
    __asm__ volatile("svc 0" : "+r"(r0) : "r"(r1), "r"(r2), "r"(r7) : "memory");
    return r0;
}

void app_print(const char *text) { linux_syscall3(4 /* write */, 1, (long)text, (long)strlen(text)); }

void _start(void) {
    int status = main();
    linux_syscall3(1 /* exit */, status, 0, 0);
    for (;;) {
    }
}
