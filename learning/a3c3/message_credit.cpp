#include "learning/a3c3/message_credit.hpp"

namespace ssl::learning {

template <class T>
void route_message_credit(const Segment<T>& seg, std::span<const Mat<T>> message_grads, bool original_map,
                          std::vector<Mat<T>>& credit, std::vector<int>& counts) {
  const int c = seg.comm;
  credit.resize(static_cast<std::size_t>(seg.agents));
  for (auto& m : credit) {
    if (m.rows() != c || m.cols() != seg.capacity) m = Mat<T>::Zero(c, seg.capacity);
    m.setZero();
  }
  counts.assign(static_cast<std::size_t>(seg.agents * seg.capacity), 0);
  if (c == 0) return;
  const bool shifted = original_map && seg.has_carry;
  for (int t = 1; t < seg.size; ++t) {
    for (int j = 0; j < seg.agents; ++j) {
      for (int k = 0; k < seg.senders; ++k) {
        int s;
        if (!shifted) {
          s = seg.sender(t, j, k);
        } else {
          s = t + 1 < seg.size ? seg.sender(t + 1, j, k) : seg.next_sender(j, k);
        }
        if (s < 0) continue;
        credit[static_cast<std::size_t>(s)].col(t - 1) += message_grads[static_cast<std::size_t>(j)].block(k * c, t, c, 1);
        counts[static_cast<std::size_t>(s * seg.capacity + t - 1)]++;
      }
    }
  }
  for (int s = 0; s < seg.agents; ++s) {
    for (int t = 0; t + 1 < seg.size; ++t) {
      const int n = counts[static_cast<std::size_t>(s * seg.capacity + t)];
      if (n > 1) credit[static_cast<std::size_t>(s)].col(t) /= static_cast<T>(n);
    }
  }
}

template void route_message_credit<float>(const Segment<float>&, std::span<const Mat<float>>, bool,
                                          std::vector<Mat<float>>&, std::vector<int>&);
template void route_message_credit<double>(const Segment<double>&, std::span<const Mat<double>>, bool,
                                           std::vector<Mat<double>>&, std::vector<int>&);

}  // namespace ssl::learning
