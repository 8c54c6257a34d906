#include "server_bridge/codec/sexp_parser.hpp"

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
  nodes_.clear();
  stack_.clear();
  last_child_.clear();
  payload_ = payload;
  if (payload.size() >= kNone) {
    return SexpError{0, "payload of " + std::to_string(payload.size()) + " bytes is too large"};
  }
  auto fail = [this](std::size_t offset, std::string message) {
    nodes_.clear();
    return SexpError{offset, std::move(message)};
  };
  auto add = [this](Node node) -> std::uint32_t {
    const auto index = static_cast<std::uint32_t>(nodes_.size());
    nodes_.push_back(node);
    if (!stack_.empty()) {
      const auto parent = stack_.back();
      auto& last = last_child_.back();
      if (last == kNone) {
        nodes_[parent].first_child = index;
      } else {
        nodes_[last].next_sibling = index;
      }
      last = index;
      ++nodes_[parent].child_count;
    }
    return index;
  };

  stack_.push_back(0);
  last_child_.push_back(kNone);
  nodes_.push_back(Node{0, 0, kNone, kNone, 0, true});  // the root, never closed by ')'

  const std::size_t n = payload.size();
  std::size_t i = 0;
  while (i < n) {
    const char c = payload[i];
    if (is_space(c)) {
      ++i;
    } else if (c == '(') {
      if (stack_.size() > limits.max_depth) return fail(i, "lists nested deeper than " + std::to_string(limits.max_depth));
      const auto index = add(Node{static_cast<std::uint32_t>(i), 0, kNone, kNone, 0, true});
      stack_.push_back(index);
      last_child_.push_back(kNone);
      ++i;
    } else if (c == ')') {
      if (stack_.size() == 1) return fail(i, "')' without a matching '('");
      if (nodes_[stack_.back()].child_count == 0) return fail(nodes_[stack_.back()].offset, "empty list '()'");
      stack_.pop_back();
      last_child_.pop_back();
      ++i;
    } else {
      if (stack_.size() == 1) return fail(i, "atom outside of any list");
      const std::size_t start = i;
      while (i < n && !is_delimiter(payload[i])) ++i;
      add(Node{static_cast<std::uint32_t>(start), static_cast<std::uint32_t>(i - start), kNone, kNone, 0, false});
    }
    if (nodes_.size() > limits.max_nodes) return fail(i, "more than " + std::to_string(limits.max_nodes) + " nodes");
  }
  if (stack_.size() > 1) return fail(nodes_[stack_.back()].offset, "list opened here is not closed");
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
