// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_NETWORK_UNDO_LOG_H
#define CGAL_FLOWREP_INTERNAL_NETWORK_UNDO_LOG_H

/// \file internal/network_undo_log.h
/// The undo record of `Curve_network`: the steps of its operations (curve and
/// region edits), as `Curve_network::undo_to()` reverts them. Not part of the API.

#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

/// One step of an operation of `Curve_network`, as `undo_to()` reverts it.
template <class Curve, class EdgeDescriptor, class FaceDescriptor>
struct Network_undo_record
{
    enum Kind
    {
      CURVE_ADDED,    // id
      CURVE_REMOVED,  // id, curve and edges before
      CURVE_PATH,     // id, curve and edges before
      REGION_STAMP,   // id, old stamp in `value`
      REGION_CREATED, // id
      REGION_SPLIT,   // id, its faces before in `faces`, the regions split off in `ids`
      REGION_MERGED   // id (the survivor), merged region in `value`, faces before in `size`
    } kind;
  std::size_t id = 0;
  std::size_t value = 0;
  Curve curve = Curve();
  std::vector<EdgeDescriptor> edges = {};
  std::vector<FaceDescriptor> faces = {};
  std::vector<std::size_t> ids = {};
  std::size_t size = 0;
};

/*
  The record: steps are kept between `begin()` and `end()` only (`record()`
  drops them otherwise), oldest first.
*/
template <class Curve, class EdgeDescriptor, class FaceDescriptor>
class Network_undo_log
{
public:
  using Record = Network_undo_record<Curve, EdgeDescriptor, FaceDescriptor>;

  /// Starts recording (if not yet) and returns the current position.
  std::size_t begin()
  {
    m_recording = true;
    return m_records.size();
  }
  /// Stops recording and forgets the record.
  void end()
  {
    m_recording = false;
    m_records.clear();
  }
  bool is_recording() const { return m_recording; }
  void record(Record r)
  {
    if(m_recording)
      m_records.push_back(std::move(r));
  }
  std::size_t size() const { return m_records.size(); }
  Record& back() { return m_records.back(); }
  void pop_back() { m_records.pop_back(); }

private:
  bool m_recording = false;     // begin() .. end()
  std::vector<Record> m_records; // oldest first
};

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_NETWORK_UNDO_LOG_H
