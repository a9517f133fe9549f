/* Linked into every Linux FMU binary by `cargo xtask fmus` (docs/platforms.md, "glibc 2.31").
 *
 * The build machine has glibc 2.36, and a library linked against it asks for the newest version
 * of each symbol: hypot@GLIBC_2.35, pthread_key_create@GLIBC_2.34, stat64@GLIBC_2.33, ...,
 * which a glibc 2.31 system (Debian 11, Ubuntu 20.04) does not have, so dlopen would fail there.
 * Each function below is a hidden local definition of one such symbol that calls the old
 * version, which every glibc since the architecture's first one still exports: the binary's
 * references then need nothing newer than 2.31. Nothing here is exported from the FMU.
 *
 * stat64 and friends did not exist as symbols before 2.33: they were inline calls of
 * __xstat64(_STAT_VER, ...) and friends, which is what the definitions below call. The
 * pthread_key_* functions lived in libpthread before 2.34, so the link also names
 * libpthread.so.0 (xtask/src/cross.rs), which is an empty stub on 2.34 and later.
 *
 * Compiled with -ffunction-sections: the definitions nothing calls are dropped by the linker.
 * `cargo xtask test` reads the highest GLIBC_x.y version every binary needs and fails above 2.31.
 */
#if defined(__x86_64__)
#define BASE "GLIBC_2.2.5"
#define FXSTATAT "GLIBC_2.4"
#define STAT_VER 1
#elif defined(__aarch64__)
#define BASE "GLIBC_2.17"
#define FXSTATAT BASE
#define STAT_VER 0
#else
#error "glibc_compat.c knows only x86_64 and aarch64"
#endif

#define HIDDEN __attribute__((visibility("hidden")))
/* Binds the undefined local name OLD_NAME to SYMBOL@VERSION (BASE unless given). */
#define OLD_AT(old_name, symbol, version) __asm__(".symver " #old_name ", " #symbol "@" version)
#define OLD(old_name, symbol) OLD_AT(old_name, symbol, BASE)

struct stat64;

extern double old_hypot(double, double);
OLD(old_hypot, hypot);
HIDDEN double hypot(double x, double y) { return old_hypot(x, y); }

extern int old_xstat64(int, const char *, struct stat64 *);
OLD(old_xstat64, __xstat64);
HIDDEN int stat64(const char *path, struct stat64 *buf) { return old_xstat64(STAT_VER, path, buf); }

extern int old_lxstat64(int, const char *, struct stat64 *);
OLD(old_lxstat64, __lxstat64);
HIDDEN int lstat64(const char *path, struct stat64 *buf) { return old_lxstat64(STAT_VER, path, buf); }

extern int old_fxstat64(int, int, struct stat64 *);
OLD(old_fxstat64, __fxstat64);
HIDDEN int fstat64(int fd, struct stat64 *buf) { return old_fxstat64(STAT_VER, fd, buf); }

extern int old_fxstatat64(int, int, const char *, struct stat64 *, int);
OLD_AT(old_fxstatat64, __fxstatat64, FXSTATAT);
HIDDEN int fstatat64(int dir, const char *path, struct stat64 *buf, int flags) {
    return old_fxstatat64(STAT_VER, dir, path, buf, flags);
}

extern int old_pthread_key_create(unsigned *, void (*)(void *));
OLD(old_pthread_key_create, pthread_key_create);
HIDDEN int pthread_key_create(unsigned *key, void (*destructor)(void *)) {
    return old_pthread_key_create(key, destructor);
}

extern int old_pthread_key_delete(unsigned);
OLD(old_pthread_key_delete, pthread_key_delete);
HIDDEN int pthread_key_delete(unsigned key) { return old_pthread_key_delete(key); }

extern void *old_pthread_getspecific(unsigned);
OLD(old_pthread_getspecific, pthread_getspecific);
HIDDEN void *pthread_getspecific(unsigned key) { return old_pthread_getspecific(key); }

extern int old_pthread_setspecific(unsigned, const void *);
OLD(old_pthread_setspecific, pthread_setspecific);
HIDDEN int pthread_setspecific(unsigned key, const void *value) {
    return old_pthread_setspecific(key, value);
}
