#pragma once
// S-expressions as both server ports speak them (protocol.md section 2): a payload is a sequence
// of lists `(a ...)(b ...)`, an argument is an atom or a nested list. The parse produces a flat
// array of nodes that point into the payload: nothing is copied, and the array is reused from
// one message to the next, so a steady stream of messages does not allocate.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ssl::server_bridge {

struct SexpError {
  std::size_t offset = 0;  // byte offset in the payload
  std::string message;
};

struct SexpLimits {
  std::size_t max_depth = 64;         // the monitor's scene graph nests about a dozen levels
  std::size_t max_nodes = 1u << 22;   // atoms and lists together
};

class SexpDocument;

// One node: an atom, or a list with children. A default view is "absent" and has no children,
// so lookups can be chained without checks (`list.find("pol").child(1)`).
class SexpView {
 public:
  SexpView() = default;

  bool valid() const { return doc_ != nullptr; }
  bool is_atom() const;
  bool is_list() const;
  std::string_view atom() const;  // empty unless an atom
  std::size_t offset() const;     // byte offset of the atom or of the '('

  SexpView first() const;  // first child of a list
  SexpView next() const;   // next sibling
  SexpView child(std::size_t index) const;
  std::size_t size() const;  // number of children

  // The atom at the head of a list: "GS" for (GS ...).
  std::string_view head() const { return first().atom(); }
  // The first child list whose head is `name`.
  SexpView find(std::string_view name) const;

  // Iterates the children (an empty range for atoms and absent views).
  class Iterator;
  Iterator begin() const;
  Iterator end() const;
  bool same_node(const SexpView& o) const { return doc_ == o.doc_ && index_ == o.index_; }

 private:
  friend class SexpDocument;
  SexpView(const SexpDocument* doc, std::uint32_t index) : doc_(doc), index_(index) {}
  const SexpDocument* doc_ = nullptr;
  std::uint32_t index_ = 0;
};

class SexpView::Iterator {
 public:
  explicit Iterator(SexpView v) : v_(v) {}
  SexpView operator*() const { return v_; }
  Iterator& operator++() {
    v_ = v_.next();
    return *this;
  }
  bool operator!=(const Iterator& o) const { return !v_.same_node(o.v_); }

 private:
  SexpView v_;
};
inline SexpView::Iterator SexpView::begin() const { return Iterator(first()); }
inline SexpView::Iterator SexpView::end() const { return Iterator(SexpView()); }

class SexpDocument {
 public:
  // Parses `payload`, which must outlive the document's views. On error the document is empty.
  std::optional<SexpError> parse(std::string_view payload, const SexpLimits& limits = {});

  // A list node holding the top-level lists.
  SexpView root() const { return node_count_ == 0 ? SexpView() : SexpView(this, 0); }
  std::size_t node_count() const { return node_count_; }

 private:
  friend class SexpView;
  static constexpr std::uint32_t kNone = 0xffffffffu;
  struct Node {
    std::uint32_t offset;
    std::uint32_t length;  // atom length; 0 for lists
    std::uint32_t first_child = kNone;
    std::uint32_t next_sibling = kNone;
    std::uint32_t child_count = 0;
    bool is_list;
  };
  struct OpenList {
    std::uint32_t node;
    std::uint32_t last;  // last child so far, kNone while empty
  };
  std::string_view payload_;
  std::vector<Node> nodes_;  // sized to a bound of the node count; only node_count_ are in use
  std::size_t node_count_ = 0;
  std::vector<OpenList> open_;
};

// Splits into tokens only, without building nodes: the lower bound a full decode is measured
// against. Returns the number of tokens, or nullopt on unbalanced parentheses.
std::optional<std::size_t> count_sexp_tokens(std::string_view payload);

}  // namespace ssl::server_bridge
