// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_H
#define CGAL_FLOWREP_H

/// \file FlowRep.h
/// \ingroup PkgFlowRepRef
/// Convenience header: includes the whole public API of the FlowRep package.

#include <CGAL/FlowRep/version.h>
#include <CGAL/FlowRep/Correlation_clustering.h>
#include <CGAL/FlowRep/Curve_network.h>
#include <CGAL/FlowRep/Network_summary.h>
#include <CGAL/FlowRep/compute_principal_curvatures.h>
#include <CGAL/FlowRep/descriptiveness.h>
#include <CGAL/FlowRep/detect_trim_curves.h>
#include <CGAL/FlowRep/flowline_costs.h>
#include <CGAL/FlowRep/extract_flowlines.h>
#include <CGAL/FlowRep/IO/write_flowlines.h>
#include <CGAL/FlowRep/Network_optimizer_options.h>
#include <CGAL/FlowRep/Network_optimizer_traits.h>
#include <CGAL/FlowRep/Pipeline_stage.h>
#include <CGAL/FlowRep/compute_curve_network.h>
#include <CGAL/FlowRep/realign_to_curvature.h>
#include <CGAL/FlowRep/regularize_network.h>

#endif // CGAL_FLOWREP_H
