// A DataReader for tests, in the spirit of Fast DDS's blackbox PubSubReader:
//   TestReader<msg::LinkKpi> reader(participant);
//   reader.filter(cft).init();
//   auto samples = reader.block_for(10);   // bounded wait, returns what arrived
// The listener takes every valid sample as it arrives, with its SampleInfo.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <fastdds/dds/core/status/SampleRejectedStatus.hpp>
#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "skylink/dds/participant.hpp"
#include "skylink/dds/topic_traits.hpp"
#include "support/wait_state.hpp"

namespace skylink::dds::testing {

template <class T>
struct Received {
  T data;
  eprosima::fastdds::dds::SampleInfo info;
};

template <class T, class PubSubT = typename TopicTraits<T>::PubSubType>
class TestReader {
 public:
  explicit TestReader(Participant& participant) : participant_(participant) {}
  ~TestReader() {
    if (reader_ != nullptr) {
      try {
        participant_.delete_reader(*reader_);
      } catch (...) {  // the participant's destructor deletes it anyway
      }
    }
  }
  TestReader(const TestReader&) = delete;
  TestReader& operator=(const TestReader&) = delete;

  // Edits the profile QoS before init().
  TestReader& qos(ReaderQosEdit edit) {
    edit_ = std::move(edit);
    return *this;
  }

  // Reads through a ContentFilteredTopic of the same participant.
  TestReader& filter(eprosima::fastdds::dds::ContentFilteredTopic& filtered_topic) {
    filtered_topic_ = &filtered_topic;
    return *this;
  }

  TestReader& init() {
    const TopicId id = TopicTraits<T>::topic;
    PubSubT type;
    if (participant_.topic(id).get_type_name() != type.getName()) {
      throw std::logic_error(std::string("TestReader: topic type is ") +
                             participant_.topic(id).get_type_name() + ", not " + type.getName());
    }
    ReaderOptions options;
    options.listener = &listener_;
    options.edit_qos = edit_;
    options.filtered_topic = filtered_topic_;
    reader_ = &participant_.create_reader(id, options);
    return *this;
  }

  // Waits until at least `writers` writers are matched; false on timeout.
  bool wait_discovery(std::size_t writers = 1,
                      std::chrono::milliseconds timeout = kDiscoveryTimeout) {
    return state_.wait_for(timeout, [&] { return listener_.matched >= writers; });
  }

  // Waits until `count` samples are waiting (or the timeout), then hands over and forgets at
  // most `count` of them, oldest first. Fewer than `count` means the wait timed out.
  std::vector<Received<T>> block_for(std::size_t count,
                                     std::chrono::milliseconds timeout = kDataTimeout) {
    state_.wait_for(timeout, [&] { return listener_.samples.size() >= count; });
    return state_.locked([&] {
      std::vector<Received<T>> out;
      const std::size_t n = std::min(count, listener_.samples.size());
      out.assign(std::make_move_iterator(listener_.samples.begin()),
                 std::make_move_iterator(listener_.samples.begin() + static_cast<long>(n)));
      listener_.samples.erase(listener_.samples.begin(),
                              listener_.samples.begin() + static_cast<long>(n));
      return out;
    });
  }

  // Waits until the reader has rejected at least `count` samples (on_sample_rejected).
  bool wait_rejected(std::uint32_t count = 1, std::chrono::milliseconds timeout = kDataTimeout) {
    return state_.wait_for(timeout, [&] { return listener_.rejected.total_count >= count; });
  }
  eprosima::fastdds::dds::SampleRejectedStatus rejected_status() {
    return state_.locked([&] { return listener_.rejected; });
  }

  // Everything received and not yet handed over.
  std::vector<Received<T>> take_all() {
    return state_.locked([&] { return std::exchange(listener_.samples, {}); });
  }

  eprosima::fastdds::dds::DataReader& reader() { return *reader_; }

 private:
  struct Listener : eprosima::fastdds::dds::DataReaderListener {
    explicit Listener(WaitState& s) : state(s) {}

    void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
      std::vector<Received<T>> batch;
      Received<T> sample;
      while (reader->take_next_sample(&sample.data, &sample.info) ==
             eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
        if (sample.info.valid_data) {  // disposals and unregistrations carry no data
          batch.push_back(sample);
        }
      }
      state.update([&] {
        samples.insert(samples.end(), std::make_move_iterator(batch.begin()),
                       std::make_move_iterator(batch.end()));
      });
    }
    void on_subscription_matched(
        eprosima::fastdds::dds::DataReader*,
        const eprosima::fastdds::dds::SubscriptionMatchedStatus& status) override {
      state.update([&] { matched = static_cast<std::size_t>(status.current_count); });
    }
    void on_sample_rejected(eprosima::fastdds::dds::DataReader*,
                            const eprosima::fastdds::dds::SampleRejectedStatus& status) override {
      state.update([&] { rejected = status; });
    }

    WaitState& state;
    // All guarded by state:
    std::size_t matched = 0;
    std::vector<Received<T>> samples;
    eprosima::fastdds::dds::SampleRejectedStatus rejected{};
  };

  Participant& participant_;
  ReaderQosEdit edit_;
  eprosima::fastdds::dds::ContentFilteredTopic* filtered_topic_ = nullptr;
  WaitState state_;
  Listener listener_{state_};
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;  // owned by participant_
};

}  // namespace skylink::dds::testing
