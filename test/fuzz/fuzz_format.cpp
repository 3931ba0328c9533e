// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
// The file extension one fuzzer writes its inputs under (see fuzz_read_mesh.cpp).
#ifndef FLOWREP_FUZZ_FORMAT
#error "compile with -DFLOWREP_FUZZ_FORMAT=\"obj\" (or off, ply)"
#endif
extern const char* const flowrep_fuzz_format;
const char* const flowrep_fuzz_format = FLOWREP_FUZZ_FORMAT;
