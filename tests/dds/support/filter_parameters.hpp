// Content filter parameters as Fast DDS hands them to a filter factory: a sequence of C
// strings, here kept alive with the strings they point to.
#pragma once

#include <fastdds/dds/core/LoanableSequence.hpp>
#include <string>
#include <vector>

namespace skylink::dds::testing {

class FilterParameters {
 public:
  explicit FilterParameters(std::vector<std::string> parameters) : strings_(std::move(parameters)) {
    using Size = eprosima::fastdds::dds::LoanableCollection::size_type;
    seq_.length(static_cast<Size>(strings_.size()));
    for (std::size_t i = 0; i < strings_.size(); ++i) {
      seq_[static_cast<Size>(i)] = strings_[i].c_str();
    }
  }
  FilterParameters(const FilterParameters&) = delete;
  FilterParameters& operator=(const FilterParameters&) = delete;

  const eprosima::fastdds::dds::LoanableSequence<const char*>& seq() const { return seq_; }

 private:
  std::vector<std::string> strings_;
  eprosima::fastdds::dds::LoanableSequence<const char*> seq_;
};

}  // namespace skylink::dds::testing
