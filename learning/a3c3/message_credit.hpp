#pragma once
// Credit routing of a3c3.md §1.4 (`input_mloss_to_output_mloss`): the gradient of receiver j's
// policy loss with respect to slot k of its message input at entry t belongs to the message that
// the slot's sender sent at entry t-1 (messages arrive one step late, §1.2). The sender is read
// from the delivery map that produced that input, and a message that reached several receivers
// gets the mean of their slices, not the sum (Decision 5). A failed delivery has no sender and
// routes nothing; a jumbled slot still credits its original sender (§1.2, Decision 7).
#include <span>
#include <vector>

#include "learning/a3c3/segment.hpp"

namespace ssl::learning {

// message_grads[j]: S·C × capacity, ∂(policy loss of j)/∂(received at t) for t = 1..size-1.
// credit[s] (C × capacity, resized once) gets, in column t = 0..size-2, the routed gradient of
// the message s sent at t; columns without any receiver are zero. original_map (Decision 1,
// quirk 1): in every segment after the first of an episode, use the map one step later.
template <class T>
void route_message_credit(const Segment<T>& segment, std::span<const Mat<T>> message_grads, bool original_map,
                          std::vector<Mat<T>>& credit, std::vector<int>& counts);

}  // namespace ssl::learning
