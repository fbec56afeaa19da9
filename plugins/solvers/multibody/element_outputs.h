// A read-only, indexed view of one output of every element of a kind, so that callers
// read sys.contact_results()[k] while the results stay with the elements that computed
// them.
#pragma once

#include <cstddef>
#include <vector>

namespace tdsim::multibody {

template <class Element, class Value, const Value& (Element::*Get)() const> class ElementOutputs {
 public:
  explicit ElementOutputs(const std::vector<Element>& elements) : elements_(&elements) {}
  const Value& operator[](std::size_t k) const { return ((*elements_)[k].*Get)(); }
  std::size_t size() const { return elements_->size(); }

 private:
  const std::vector<Element>* elements_;
};

}  // namespace tdsim::multibody
