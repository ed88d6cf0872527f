#pragma once
// Properties that an instance's world makes true whatever the search finds:
// no run of the model can violate them, by the world's laws and facts of the
// instance fixed before the search (its codebook, its geometry). A report
// then says why the property holds, not only that it does
// (docs/model-semantics.md, "Properties true by construction").

#include <string_view>

#include "morphcheck/model/abstract_model.hpp"
#include "morphcheck/properties/property.hpp"

namespace morphcheck::properties {

/// The reason no run of `model` can violate `p`, as a JSON value
/// ("exclusive-world occupancy"), or empty when the search decides it.
std::string_view holds_by(const model::AbstractModel& model, PropertyId p);
/// The same reason in words for a text report ("the exclusive world's occupancy").
std::string_view holds_by_words(std::string_view reason);

}  // namespace morphcheck::properties
