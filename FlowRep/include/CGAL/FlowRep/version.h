// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_VERSION_H
#define CGAL_FLOWREP_VERSION_H

/// \file version.h
/// \ingroup PkgFlowRepRef
/// The version of the FlowRep package.

namespace CGAL {
namespace FlowRep {

/// \ingroup PkgFlowRepRef
/// The package version as "major.minor.patch".
inline constexpr const char* version_string = "0.1.0";

/// \ingroup PkgFlowRepRef
/// The version of the `network.json` schema written by the `flowrep` tool
/// (doc/json_schema.md).
inline constexpr int json_schema_version = 1;

} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_VERSION_H
