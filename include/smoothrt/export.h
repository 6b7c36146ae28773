// SMOOTHRT_API marks what libsmoothrt.so exports: the public API and nothing
// else (the library is built with hidden visibility, so the internals stay
// private and the dynamic symbol table stays small).
#pragma once

#if defined(__GNUC__) || defined(__clang__)
#define SMOOTHRT_API __attribute__((visibility("default")))
#else
#define SMOOTHRT_API
#endif
