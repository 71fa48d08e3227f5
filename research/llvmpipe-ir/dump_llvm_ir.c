// LD_PRELOAD library: writes each LLVM module llvmpipe optimises (LLVMRunPasses) before and after
// the passes, to $HOOK_DIR/mN.before.ll and mN.after.ll (research/llvmpipe-ir/README.md).
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
typedef void* V;
V LLVMRunPasses(V m, const char* passes, V tm, V opts) {
  static V (*real)(V, const char*, V, V);
  static char* (*print)(V);
  static void (*dispose)(char*);
  if (!real) {
    real = dlvsym(RTLD_NEXT, "LLVMRunPasses", "LLVM_15");
    if (!real) real = dlsym(RTLD_NEXT, "LLVMRunPasses");
    print = dlsym(RTLD_DEFAULT, "LLVMPrintModuleToString");
    dispose = dlsym(RTLD_DEFAULT, "LLVMDisposeMessage");
  }
  static int k = 0;
  const char* dir = getenv("HOOK_DIR");
  char path[512];
  int i = k++;
  if (dir) {
    snprintf(path, sizeof path, "%s/m%d.before.ll", dir, i);
    FILE* o = fopen(path, "w"); fprintf(o, "; passes: %s\n", passes); char* s = print(m); fputs(s, o); fclose(o); dispose(s);
  }
  V r = real(m, passes, tm, opts);
  if (dir) {
    snprintf(path, sizeof path, "%s/m%d.after.ll", dir, i);
    FILE* o = fopen(path, "w"); char* s = print(m); fputs(s, o); fclose(o); dispose(s);
  }
  return r;
}
