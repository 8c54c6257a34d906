#include "server_bridge/codec/sexp_parser.hpp"

#include <algorithm>

namespace ssl::server_bridge {
namespace {

constexpr bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
constexpr bool is_delimiter(char c) { return c == '(' || c == ')' || is_space(c); }

}  // namespace

bool SexpView::is_atom() const { return doc_ && !doc_->nodes_[index_].is_list; }
bool SexpView::is_list() const { return doc_ && doc_->nodes_[index_].is_list; }

std::string_view SexpView::atom() const {
  if (!is_atom()) return {};
  const auto& n = doc_->nodes_[index_];
  return doc_->payload_.substr(n.offset, n.length);
}

std::size_t SexpView::offset() const { return doc_ ? doc_->nodes_[index_].offset : 0; }

SexpView SexpView::first() const {
  if (!doc_) return {};
  const auto c = doc_->nodes_[index_].first_child;
  return c == SexpDocument::kNone ? SexpView() : SexpView(doc_, c);
}

SexpView SexpView::next() const {
  if (!doc_) return {};
  const auto s = doc_->nodes_[index_].next_sibling;
  return s == SexpDocument::kNone ? SexpView() : SexpView(doc_, s);
}

SexpView SexpView::child(std::size_t index) const {
  SexpView v = first();
  for (std::size_t i = 0; i < index && v.valid(); ++i) v = v.next();
  return v;
}

std::size_t SexpView::size() const { return doc_ ? doc_->nodes_[index_].child_count : 0; }

SexpView SexpView::find(std::string_view name) const {
  for (SexpView c = first(); c.valid(); c = c.next()) {
    if (c.is_list() && c.head() == name) return c;
  }
  return {};
}

std::optional<SexpError> SexpDocument::parse(std::string_view payload, const SexpLimits& limits) {
  payload_ = payload;
  node_count_ = 0;
  if (payload.size() >= kNone) {
    return SexpError{0, "payload of " + std::to_string(payload.size()) + " bytes is too large"};
  }
  // The node array only ever grows, so after the first messages of a stream it never
  // allocates; nodes are written by index, with one capacity check per node.
  const std::size_t bound = limits.max_nodes + 1;
  if (nodes_.size() < 64) nodes_.resize(64);
  Node* nodes = nodes_.data();
  std::uint32_t count = 0;
  auto fail = [](std::size_t offset, std::string message) { return SexpError{offset, std::move(message)}; };
  open_.clear();
  nodes[count++] = Node{0, 0, kNone, kNone, 0, true};  // the root, never closed by ')'
  open_.push_back({0, kNone});
  auto link = [&](std::uint32_t index) {
    OpenList& parent = open_.back();
    if (parent.last == kNone) {
      nodes[parent.node].first_child = index;
    } else {
      nodes[parent.last].next_sibling = index;
    }
    parent.last = index;
    ++nodes[parent.node].child_count;
  };

  const char* const data = payload.data();
  const std::size_t n = payload.size();
  std::size_t i = 0;
  while (i < n) {
    const char c = data[i];
    if (is_space(c)) {
      ++i;
      continue;
    }
    if (count >= bound) return fail(i, "more than " + std::to_string(limits.max_nodes) + " nodes");
    if (count == nodes_.size()) {
      nodes_.resize(std::min(bound, 2 * nodes_.size()));
      nodes = nodes_.data();
    }
    if (c == '(') {
      if (open_.size() > limits.max_depth) return fail(i, "lists nested deeper than " + std::to_string(limits.max_depth));
      const std::uint32_t index = count++;
      nodes[index] = Node{static_cast<std::uint32_t>(i), 0, kNone, kNone, 0, true};
      link(index);
      open_.push_back({index, kNone});
      ++i;
    } else if (c == ')') {
      if (open_.size() == 1) return fail(i, "')' without a matching '('");
      if (open_.back().last == kNone) return fail(nodes[open_.back().node].offset, "empty list '()'");
      open_.pop_back();
      ++i;
    } else {
      if (open_.size() == 1) return fail(i, "atom outside of any list");
      const std::size_t start = i;
      while (i < n && !is_delimiter(data[i])) ++i;
      const std::uint32_t index = count++;
      nodes[index] = Node{static_cast<std::uint32_t>(start), static_cast<std::uint32_t>(i - start), kNone, kNone, 0, false};
      link(index);
    }
  }
  if (open_.size() > 1) return fail(nodes[open_.back().node].offset, "list opened here is not closed");
  node_count_ = count;
  return std::nullopt;
}

std::optional<std::size_t> count_sexp_tokens(std::string_view payload) {
  std::size_t tokens = 0;
  long depth = 0;
  const std::size_t n = payload.size();
  for (std::size_t i = 0; i < n;) {
    const char c = payload[i];
    if (is_space(c)) {
      ++i;
      continue;
    }
    ++tokens;
    if (c == '(') {
      ++depth;
      ++i;
    } else if (c == ')') {
      if (--depth < 0) return std::nullopt;
      ++i;
    } else {
      while (i < n && !is_delimiter(payload[i])) ++i;
    }
  }
  if (depth != 0) return std::nullopt;
  return tokens;
}

}  // namespace ssl::server_bridge
