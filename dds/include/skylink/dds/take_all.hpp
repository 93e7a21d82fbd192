// Takes every sample a reader holds, in batches, and hands each to a function.
//
// Why not take_next_sample in a loop: on a keyed reader Fast DDS 2.9 looks for the next
// sample by walking the instances from the first one on every call, so emptying a reader
// with one sample in each of N instances costs O(N^2). With 10,000 UAVs that walk dominated
// the service's CPU. take() with a batch walks the instances once per batch, and a short
// batch ends the loop without the extra walk that only reports NO_DATA.
#pragma once

#include <cstdint>
#include <fastdds/dds/core/LoanableSequence.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

namespace skylink::dds {

inline constexpr std::int32_t kTakeBatch = 512;

// f(const T& sample, const SampleInfo& info) for each sample, valid data or not. The loan is
// returned even if f throws.
template <class T, class F>
void take_all(eprosima::fastdds::dds::DataReader& reader, F&& f, std::int32_t batch = kTakeBatch) {
  namespace fdds = eprosima::fastdds::dds;
  fdds::LoanableSequence<T> data;
  fdds::SampleInfoSeq infos;
  while (reader.take(data, infos, batch) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
    struct Loan {
      fdds::DataReader& reader;
      fdds::LoanableSequence<T>& data;
      fdds::SampleInfoSeq& infos;
      ~Loan() { reader.return_loan(data, infos); }
    } loan{reader, data, infos};
    const fdds::LoanableCollection::size_type taken = infos.length();
    for (fdds::LoanableCollection::size_type i = 0; i < taken; ++i) {
      f(static_cast<const T&>(data[i]), static_cast<const fdds::SampleInfo&>(infos[i]));
    }
    // A short batch usually emptied the reader: then no second walk just to hear NO_DATA.
    // Usually, not always: Fast DDS 2.9 does not call the listener again for a sample that
    // arrived while this one ran, and at 10,000 UAVs such samples were left in the reader
    // for good (UAVs that never got their KPI). The unread count is a counter, not a walk.
    if (taken < static_cast<fdds::LoanableCollection::size_type>(batch) &&
        reader.get_unread_count(false) == 0) {
      break;
    }
  }
}

}  // namespace skylink::dds
