#include "argus/bus/endpoints.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace argus::bus {

namespace {

std::string topic_name(const EndpointOptions& options, const char* contract_name) {
  return options.topic_name.empty() ? std::string(contract_name) : options.topic_name;
}

Qos with_partitions(Qos qos, const EndpointOptions& options) {
  if (!options.partitions.empty()) {
    qos.partitions(options.partitions);
  }
  return qos;
}

Qos with_writer_options(Qos qos, const EndpointOptions& options) {
  if (options.durable_depth < 0) {
    throw std::invalid_argument("durable_depth must be >= 0 (0: the topic's default)");
  }
  if (options.durable_depth > 0) {
    qos.durability_service_keep_last(options.durable_depth);
  }
  return with_partitions(std::move(qos), options);
}

}  // namespace

template <class TopicTraits>
TypedWriter<TopicTraits>::TypedWriter(const Participant& participant,
                                      const EndpointOptions& options)
    : topic_(participant, TopicTraits::descriptor(), topic_name(options, TopicTraits::kName)),
      writer_(participant, topic_, with_writer_options(TopicTraits::writer_qos(), options)) {}

template <class TopicTraits>
void TypedWriter<TopicTraits>::write(const Record& record) const {
  const typename TopicTraits::Sample sample(record);
  writer_.write(&sample.get());
}

template <class TopicTraits>
std::uint32_t TypedWriter<TopicTraits>::write_with_back_pressure(
    const Record& record, std::chrono::nanoseconds patience) const {
  const typename TopicTraits::Sample sample(record);
  const auto give_up = std::chrono::steady_clock::now() + patience;
  for (std::uint32_t timeouts = 0;; ++timeouts) {
    try {
      writer_.write(&sample.get());
      return timeouts;
    } catch (const DdsError& e) {
      if (e.code() != DDS_RETCODE_TIMEOUT || std::chrono::steady_clock::now() >= give_up) throw;
    }
  }
}

namespace {

// The shard content filter (EndpointOptions::shard): Cyclone calls it for every sample that
// arrives for a reader of the topic entity, before the sample enters the reader's history.
template <class TopicTraits>
bool in_shard(const void* sample, void* arg) {
  const auto& shard = *static_cast<const Shard*>(arg);
  const auto& wire = *static_cast<const typename TopicTraits::Wire*>(sample);
  return owns(shard, TopicTraits::shard_key(wire));
}

template <class TopicTraits>
std::unique_ptr<const Shard> checked_shard(const EndpointOptions& options) {
  if (!options.shard) return nullptr;
  validate(*options.shard);
  if constexpr (requires(const typename TopicTraits::Wire& w) { TopicTraits::shard_key(w); }) {
    return std::make_unique<const Shard>(*options.shard);
  } else {
    throw std::invalid_argument(std::string("a shard filter applies to the OD topics only, not ") +
                                TopicTraits::kName);
  }
}

// A topic entity of the reader's own, with the shard filter set before the reader exists
// (Cyclone's filters belong to the topic entity: dds_set_topic_filter_extended).
template <class TopicTraits>
Topic reader_topic(const Participant& participant, const EndpointOptions& options,
                   const Shard* shard) {
  Topic topic(participant, TopicTraits::descriptor(), topic_name(options, TopicTraits::kName));
  if constexpr (requires(const typename TopicTraits::Wire& w) { TopicTraits::shard_key(w); }) {
    if (shard != nullptr) {
      dds_topic_filter filter{};
      filter.mode = DDS_TOPIC_FILTER_SAMPLE_ARG;
      filter.f.sample_arg = &in_shard<TopicTraits>;
      filter.arg = const_cast<Shard*>(shard);  // read only, by in_shard
      check(dds_set_topic_filter_extended(topic.handle(), &filter),
            "dds_set_topic_filter_extended");
    }
  }
  return topic;
}

template <class TopicTraits>
Qos with_reader_options(Qos qos, const EndpointOptions& options) {
  if (options.max_samples < 0) {
    throw std::invalid_argument("max_samples must be >= 0 (0: the topic's default)");
  }
  if (options.max_samples > 0) {
    if constexpr (requires(const typename TopicTraits::Wire& w) { TopicTraits::shard_key(w); }) {
      qos.max_samples(options.max_samples);
    } else {
      throw std::invalid_argument(
          std::string("max_samples applies to the OD topics' readers only, not ") +
          TopicTraits::kName);
    }
  }
  return with_partitions(std::move(qos), options);
}

}  // namespace

template <class TopicTraits>
TypedReader<TopicTraits>::TypedReader(const Participant& participant,
                                      const EndpointOptions& options)
    : shard_(checked_shard<TopicTraits>(options)),
      topic_(reader_topic<TopicTraits>(participant, options, shard_.get())),
      reader_(participant, topic_,
              with_reader_options<TopicTraits>(TopicTraits::reader_qos(), options)) {}

template <class TopicTraits>
std::vector<typename TypedReader<TopicTraits>::Result> TypedReader<TopicTraits>::take(
    std::size_t max_samples) {
  std::vector<Result> results;
  take(max_samples, results);
  return results;
}

template <class TopicTraits>
std::size_t TypedReader<TopicTraits>::take(std::size_t max_samples, std::vector<Result>& results) {
  results.clear();
  // Instances already counted as disposed / writerless in this take (samples of one instance
  // all carry its current instance state).
  std::vector<dds_instance_handle_t> disposed;
  std::vector<dds_instance_handle_t> writerless;
  const auto note = [](std::vector<dds_instance_handle_t>& seen, dds_instance_handle_t instance,
                       std::uint64_t& counter) {
    if (std::find(seen.begin(), seen.end(), instance) == seen.end()) {
      seen.push_back(instance);
      ++counter;
    }
  };
  reader_.take_each(max_samples, [&](const void* data, const dds_sample_info_t& info) {
    if (info.instance_state == DDS_IST_NOT_ALIVE_DISPOSED) {
      note(disposed, info.instance_handle, counters_.disposed_instances);
    } else if (info.instance_state == DDS_IST_NOT_ALIVE_NO_WRITERS) {
      note(writerless, info.instance_handle, counters_.writerless_instances);
    }
    if (!info.valid_data) {
      return;  // a lifecycle notification: only the key fields are set
    }
    Result result = to_record(*static_cast<const typename TopicTraits::Wire*>(data));
    if (std::holds_alternative<ConversionError>(result)) {
      ++counters_.conversion_errors;
    } else {
      ++counters_.records;
    }
    results.push_back(std::move(result));
  });
  return results.size();
}

template class TypedWriter<detail::OrbitStateTopic>;
template class TypedReader<detail::OrbitStateTopic>;
template class TypedWriter<detail::ManeuverReportTopic>;
template class TypedReader<detail::ManeuverReportTopic>;
template class TypedWriter<detail::TrackEventTopic>;
template class TypedReader<detail::TrackEventTopic>;
template class TypedWriter<detail::ElementSetTopic>;
template class TypedReader<detail::ElementSetTopic>;

}  // namespace argus::bus
