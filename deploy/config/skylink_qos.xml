<?xml version="1.0" encoding="UTF-8"?>
<!--
  Skylink DDS QoS profiles (Fast DDS 2.9 XML profiles format).

  One profile per (topic, side), applied by name by the DDS library (dds/), plus the
  readers of a shard (skylink_<topic>_reader_shard) and of skylink-monitor
  (skylink_<topic>_reader_monitor), at the end:
    skylink_participant
    skylink_registration_writer          (agent)    skylink_registration_reader          (service)
    skylink_registration_status_writer   (service)  skylink_registration_status_reader   (agent)
    skylink_link_kpi_writer              (service)  skylink_link_kpi_reader              (agent)
    skylink_speed_command_writer         (agent)    skylink_speed_command_reader         (service)
    skylink_link_kpi_batch_writer        (service)  skylink_link_kpi_batch_reader        (agent)
    skylink_speed_command_batch_writer   (agent)    skylink_speed_command_batch_reader   (service)
  docs/dds.md explains each choice; the comments below give the short reason.

  Fleet size. Every keyed endpoint, writer AND reader, is sized for 10,000 UAVs
  (max_instances = 10000, max_samples = max_instances * depth). The Fast DDS default is
  max_instances = 10: an endpoint left at the default silently stops taking new UAVs after
  the tenth (the writer refuses the write, the reader rejects the sample). A larger fleet
  raises these numbers here, or with the fleet-size override in C++ (dds/).

  What this file cannot hold in Fast DDS 2.9, and dds/ sets in C++ instead:
    - flow controllers (the 2.9 XML parser rejects them);
    - writer_resource_limits.reader_filters_allocation (writer-side content filtering slots).

  Every writer keeps a 5 ms nackSupressionDuration (Fast DDS default 0). After each sample
  sent, a reliable writer arms a per-reader timer for this long; at 0 it fires at once, so
  every sample woke the participant's event thread, which then took the writer's lock
  against the next write: at 100 UAVs that was a thread wake per KPI and per command. At
  5 ms one wake covers every sample sent to that reader within 5 ms. What it could cost is
  repair: a NACK for a sample sent less than 5 ms ago is ignored. None comes that soon: a
  reader NACKs in answer to a HEARTBEAT, after its heartbeatResponseDelay (Fast DDS default
  5 ms, not changed here) (docs/dds.md, "QoS per topic").

  Liveliness is left at the default (AUTOMATIC, infinite lease) on purpose: writer-side
  content filtering in 2.9 only works while the writer's liveliness lease is infinite.
  A dead agent is detected by the service's own per-UAV deadline, not by DDS.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>

    <!-- One participant per process (about 120 fit on one host per domain). Default
         transports (UDPv4 and shared memory) and simple discovery: no setup on one host. -->
    <participant profile_name="skylink_participant">
      <rtps>
        <name>skylink</name>
        <!-- Participant lease 5 s, announced every 1 s (Fast DDS default: 20 s, every 3 s).
             A killed participant's endpoints are unmatched after the lease: an agent takes a
             restarted service's acceptance only once the service that accepted its flight
             is unmatched (docs/dds.md, "Threat model"), and the restarted service expires a
             UAV that sends no command within service.command_deadline_s (10 s), so the
             lease must stay well below that deadline. Four lost announcements in a row are
             tolerated. -->
        <builtin>
          <discovery_config>
            <leaseDuration>
              <sec>5</sec>
            </leaseDuration>
            <leaseAnnouncement>
              <sec>1</sec>
            </leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <!-- ================================================================================
         skylink/registration: agent -> service, one sample per UAV and mission.
         RELIABLE + TRANSIENT_LOCAL + KEEP_LAST 1: the writer keeps the latest registration
         of each UAV, so a service that restarts (or starts after the agents) receives every
         live registration again. Older registrations of the same UAV are of no use.
         DYNAMIC_REUSABLE memory on the writer: the type is bounded by 1024 waypoints (about
         16 KiB), but almost every sample is a few hundred bytes, and the writer keeps one per
         UAV; preallocating the bound for 10,000 UAVs would cost about 160 MiB. The reader
         preallocates (see there). Low rate: synchronous publishing.
         ================================================================================ -->
    <data_writer profile_name="skylink_registration_writer">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>1</depth>
        </historyQos>
        <resourceLimitsQos>
          <max_samples>10000</max_samples>
          <max_instances>10000</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
          <allocated_samples>16</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>TRANSIENT_LOCAL</kind>
        </durability>
        <publishMode>
          <kind>SYNCHRONOUS</kind>
        </publishMode>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
      <!-- A sample lost on the way (a dropped UDP datagram) is repaired only after the
           reader hears a HEARTBEAT; at Fast DDS's default period (3 s) that was a 2.5-3 s
           loop p99 between network-namespace hosts. -->
      <times>
        <heartbeatPeriod>
          <sec>0</sec>
          <nanosec>100000000</nanosec>
        </heartbeatPeriod>
        <nackSupressionDuration>
          <sec>0</sec>
          <nanosec>5000000</nanosec>
        </nackSupressionDuration>
      </times>
    </data_writer>

    <!-- KEEP_ALL, 4 per UAV, on the reader (the writers keep 1): two writers' registrations
         of one uav_id are both kept until the service takes them, in the order they came, so
         a copy written the moment the owner's appears cannot replace the owner's before the
         service reads it (docs/dds.md, "Threat model"); a writer that floods one uav_id is
         held back by reliability, not the others. -->
    <!-- No instance or sample bound on the service's readers (0 = unlimited; the fleet-size
         override leaves them so): a participant that keeps 100,000 uav_ids alive would
         otherwise fill the table, and DDS would refuse a newcomer's registration before the
         service sees it. The service's own bounds (max_uavs, the per-participant quota) decide
         who is served; an idle instance costs the reader a few hundred bytes. -->
    <data_reader profile_name="skylink_registration_reader">
      <topic>
        <historyQos>
          <kind>KEEP_ALL</kind>
        </historyQos>
        <resourceLimitsQos>
          <max_samples>0</max_samples>
          <max_instances>0</max_instances>
          <max_samples_per_instance>4</max_samples_per_instance>
          <allocated_samples>16</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <!-- TRANSIENT_LOCAL on the reader asks the writers for what they wrote before the
             reader existed: the restarted-service case. -->
        <durability>
          <kind>TRANSIENT_LOCAL</kind>
        </durability>
      </qos>
      <!-- PREALLOCATED_WITH_REALLOC, not DYNAMIC_REUSABLE: with Fast DDS 2.9 a dynamic
           (DYNAMIC or DYNAMIC_REUSABLE) reader lost the registrations that an agent wrote
           over shared memory after the match, all but the first one or two (found with
           skylink-stress's registration ramp). Samples are taken at once, so the pool stays
           near allocated_samples buffers of the type's bound. -->
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>

    <!-- ================================================================================
         skylink/registration_status: service -> agent, one sample per registration.
         RELIABLE + TRANSIENT_LOCAL + KEEP_LAST 1: an agent whose reader matches after the
         service answered still gets the latest answer for its UAV. Low rate: synchronous.
         ================================================================================ -->
    <!-- Unbounded instances: one per registration (status.idl), so the answers to a flood of
         rejected registrations (each kept for service.done_linger_s) cannot take the
         instances a legitimate acceptance needs. The service caps the answers it keeps per
         participant (docs/dds.md, "Threat model"). -->
    <data_writer profile_name="skylink_registration_status_writer">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>1</depth>
        </historyQos>
        <resourceLimitsQos>
          <max_samples>0</max_samples>
          <max_instances>0</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
          <allocated_samples>100</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>TRANSIENT_LOCAL</kind>
        </durability>
        <publishMode>
          <kind>SYNCHRONOUS</kind>
        </publishMode>
      </qos>
      <!-- A sample lost on the way (a dropped UDP datagram) is repaired only after the
           reader hears a HEARTBEAT; at Fast DDS's default period (3 s) that was a 2.5-3 s
           loop p99 between network-namespace hosts. -->
      <times>
        <heartbeatPeriod>
          <sec>0</sec>
          <nanosec>100000000</nanosec>
        </heartbeatPeriod>
        <nackSupressionDuration>
          <sec>0</sec>
          <nanosec>5000000</nanosec>
        </nackSupressionDuration>
      </times>
    </data_writer>

    <!-- KEEP_LAST 4 on the reader (the writer keeps 1): a status and the next one of the same
         UAV (an EXPIRED after the acceptance, a second acceptance from a restarted service)
         are both kept until the listener takes them. -->
    <data_reader profile_name="skylink_registration_status_reader">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>4</depth>
        </historyQos>
        <resourceLimitsQos>
          <max_samples>40000</max_samples>
          <max_instances>10000</max_instances>
          <max_samples_per_instance>4</max_samples_per_instance>
          <allocated_samples>100</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>TRANSIENT_LOCAL</kind>
        </durability>
      </qos>
    </data_reader>

    <!-- ================================================================================
         skylink/link_kpi: service -> agent, one sample per UAV and segment: the hot path.
         RELIABLE: a lost KPI would stall the UAV's lock-step loop (no command follows).
         VOLATILE: a KPI is only useful to the agent that is flying the UAV now; a late
         joiner must not replay old segments into its learner.
         KEEP_LAST 4: in lock-step at most one KPI per UAV is in flight; 4 leaves room for the
         real-time clock, where a slow agent may fall a few segments behind, while keeping
         the history bounded per UAV.
         SYNCHRONOUS publish mode: the service's workers send the sample themselves, with no
         hand-over to Fast DDS's sender thread. Measured with skylink-stress on the 2-core
         host (docs/performance.md, "DDS"), 1000 UAVs over 4 agent processes: ~10,000
         segments/s with synchronous KPIs and asynchronous commands, against ~6,500 with
         both asynchronous.
         ================================================================================ -->
    <data_writer profile_name="skylink_link_kpi_writer">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>4</depth>
        </historyQos>
        <resourceLimitsQos>
          <max_samples>40000</max_samples>
          <max_instances>10000</max_instances>
          <max_samples_per_instance>4</max_samples_per_instance>
          <allocated_samples>1000</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
        <publishMode>
          <kind>SYNCHRONOUS</kind>
        </publishMode>
      </qos>
      <!-- A sample lost on the way (a dropped UDP datagram) is repaired only after the
           reader hears a HEARTBEAT; at Fast DDS's default period (3 s) that was a 2.5-3 s
           loop p99 between network-namespace hosts. -->
      <times>
        <heartbeatPeriod>
          <sec>0</sec>
          <nanosec>100000000</nanosec>
        </heartbeatPeriod>
        <nackSupressionDuration>
          <sec>0</sec>
          <nanosec>5000000</nanosec>
        </nackSupressionDuration>
      </times>
    </data_writer>

    <data_reader profile_name="skylink_link_kpi_reader">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>4</depth>
        </historyQos>
        <resourceLimitsQos>
          <max_samples>40000</max_samples>
          <max_instances>10000</max_instances>
          <max_samples_per_instance>4</max_samples_per_instance>
          <allocated_samples>1000</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
      </qos>
    </data_reader>

    <!-- ================================================================================
         skylink/speed_command: agent -> service, one sample per UAV and segment: hot path.
         RELIABLE + VOLATILE + KEEP_LAST and a SYNCHRONOUS writer, as for link_kpi. Write
         from a thread of your own, not from inside a listener: skylink-agent queues its
         commands for one sender thread. A synchronous write inside the KPI listener stalled
         whole agent processes for seconds at 1000 UAVs, and an ASYNCHRONOUS writer's
         flow-controller thread took more than half of an agent process's CPU.
         The reader keeps 8 per UAV rather than 4: commands for one UAV may come from a
         hostile writer too (the service rejects them by writer GUID), and a deeper queue
         makes it harder for such a flood to push the genuine command out before the
         service takes it. No DEADLINE here: the service times out silent UAVs itself,
         per UAV, with its own configurable deadline.
         ================================================================================ -->
    <data_writer profile_name="skylink_speed_command_writer">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>4</depth>
        </historyQos>
        <resourceLimitsQos>
          <max_samples>40000</max_samples>
          <max_instances>10000</max_instances>
          <max_samples_per_instance>4</max_samples_per_instance>
          <allocated_samples>1000</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
        <publishMode>
          <kind>SYNCHRONOUS</kind>
        </publishMode>
      </qos>
      <!-- A sample lost on the way (a dropped UDP datagram) is repaired only after the
           reader hears a HEARTBEAT; at Fast DDS's default period (3 s) that was a 2.5-3 s
           loop p99 between network-namespace hosts. -->
      <times>
        <heartbeatPeriod>
          <sec>0</sec>
          <nanosec>100000000</nanosec>
        </heartbeatPeriod>
        <nackSupressionDuration>
          <sec>0</sec>
          <nanosec>5000000</nanosec>
        </nackSupressionDuration>
      </times>
    </data_writer>

    <!-- KEEP_ALL within 8 samples per UAV: Fast DDS may queue several samples of one instance
         before the listener runs (a datagram holds many), and with KEEP_LAST a flood of
         foreign commands for a UAV would silently push out its agent's genuine one. With
         KEEP_ALL a full queue rejects the sample and the reliable writer sends it again. -->
    <!-- Unbounded instances, as the registration reader (above): commands for 100,000
         invented uav_ids must not fill the table before a newcomer's. -->
    <data_reader profile_name="skylink_speed_command_reader">
      <topic>
        <historyQos>
          <kind>KEEP_ALL</kind>
        </historyQos>
        <resourceLimitsQos>
          <max_samples>0</max_samples>
          <max_instances>0</max_instances>
          <max_samples_per_instance>8</max_samples_per_instance>
          <allocated_samples>1000</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
      </qos>
    </data_reader>

    <!-- ================================================================================
         Batched delivery (batch.idl): skylink/link_kpi_batch (service -> agent) and
         skylink/speed_command_batch (agent -> service), one instance per batch (an agent
         process's batch_id), one sample per round carrying up to MAX_BATCH_UAVS (256)
         entries, about 38 KiB full (batch.idl says why not more).
         RELIABLE + VOLATILE, as the per-UAV KPI and command topics they replace.
         KEEP_ALL within 256 samples per batch, on writers and readers: a batch carries many
         UAVs' segments, so no sample may replace an older one (KEEP_LAST would drop a whole
         round for a reader that is a few samples behind). A reliable writer frees a sample
         once every reader acknowledged it, at the latest at the next heartbeat (100 ms); a
         batch writes at most a few hundred samples a second (a flush every 2 ms at worst,
         docs/dds.md "Batched delivery"), so 256 holds more than the samples of one heartbeat
         period; only a reader that does not keep up fills it, and then the writer blocks up
         to max_blocking_time (1 s) rather than drop a batch.
         No instance bound (0): the batches are bounded by the UAVs the service serves.
         DYNAMIC_REUSABLE memory: a sample is allocated at its own size (many are below the
         type's 38 KiB bound) and reused; preallocating the bound for 256 slots would cost
         9.5 MiB per endpoint.
         SYNCHRONOUS publish mode, as for the per-UAV topics (a sample is never fragmented).
         ================================================================================ -->
    <data_writer profile_name="skylink_link_kpi_batch_writer">
      <topic>
        <historyQos>
          <kind>KEEP_ALL</kind>
        </historyQos>
        <resourceLimitsQos>
          <max_samples>0</max_samples>
          <max_instances>0</max_instances>
          <max_samples_per_instance>256</max_samples_per_instance>
          <allocated_samples>16</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time>
            <sec>1</sec>
          </max_blocking_time>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
        <publishMode>
          <kind>SYNCHRONOUS</kind>
        </publishMode>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
      <times>
        <heartbeatPeriod>
          <sec>0</sec>
          <nanosec>100000000</nanosec>
        </heartbeatPeriod>
        <nackSupressionDuration>
          <sec>0</sec>
          <nanosec>5000000</nanosec>
        </nackSupressionDuration>
      </times>
    </data_writer>

    <data_reader profile_name="skylink_link_kpi_batch_reader">
      <topic>
        <historyQos>
          <kind>KEEP_ALL</kind>
        </historyQos>
        <resourceLimitsQos>
          <max_samples>0</max_samples>
          <max_instances>0</max_instances>
          <max_samples_per_instance>256</max_samples_per_instance>
          <allocated_samples>16</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>

    <data_writer profile_name="skylink_speed_command_batch_writer">
      <topic>
        <historyQos>
          <kind>KEEP_ALL</kind>
        </historyQos>
        <resourceLimitsQos>
          <max_samples>0</max_samples>
          <max_instances>0</max_instances>
          <max_samples_per_instance>256</max_samples_per_instance>
          <allocated_samples>16</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time>
            <sec>1</sec>
          </max_blocking_time>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
        <publishMode>
          <kind>SYNCHRONOUS</kind>
        </publishMode>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
      <times>
        <heartbeatPeriod>
          <sec>0</sec>
          <nanosec>100000000</nanosec>
        </heartbeatPeriod>
        <nackSupressionDuration>
          <sec>0</sec>
          <nanosec>5000000</nanosec>
        </nackSupressionDuration>
      </times>
    </data_writer>

    <!-- The service's reader: unbounded instances as its per-UAV command reader (a peer
         inventing batch_ids cannot fill the table before a genuine batch), each bounded. -->
    <data_reader profile_name="skylink_speed_command_batch_reader">
      <topic>
        <historyQos>
          <kind>KEEP_ALL</kind>
        </historyQos>
        <resourceLimitsQos>
          <max_samples>0</max_samples>
          <max_instances>0</max_instances>
          <max_samples_per_instance>256</max_samples_per_instance>
          <allocated_samples>16</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>

    <!-- ================================================================================
         Shards (skylink-netsvc with service.shard_uav_ids): the registration and command
         readers of a service that flies only a range of uav_ids. The agents' writers leave
         the filtering to these readers (writer-side filtering made Fast DDS 2.9 report lost
         samples and spin in GAP building, docs/dds.md "Shards"), so every shard receives every
         UAV's samples: its readers cannot be sized for its own share and have no instance or
         sample bound (0 = unlimited; the fleet-size override leaves an unlimited profile
         unlimited). Samples per instance stay bounded. KEEP_LAST for commands here: KEEP_ALL
         filled the instances with the other shards' commands and rejected thousands.
         ================================================================================ -->
    <!-- KEEP_LAST 4 (not the plain reader's KEEP_ALL 4): a shard's KEEP_ALL reader rejected
         samples, as for commands below. Four registrations of one uav_id still fit before the
         service takes them. -->
    <data_reader profile_name="skylink_registration_reader_shard">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>4</depth>
        </historyQos>
        <resourceLimitsQos>
          <max_samples>0</max_samples>
          <max_instances>0</max_instances>
          <max_samples_per_instance>4</max_samples_per_instance>
          <allocated_samples>16</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>TRANSIENT_LOCAL</kind>
        </durability>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>

    <data_reader profile_name="skylink_speed_command_reader_shard">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>8</depth>
        </historyQos>
        <resourceLimitsQos>
          <max_samples>0</max_samples>
          <max_instances>0</max_instances>
          <max_samples_per_instance>8</max_samples_per_instance>
          <allocated_samples>1000</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
      </qos>
    </data_reader>

    <!-- ================================================================================
         skylink-monitor (docs/monitor.md): a read-only participant that watches the fleet.
         It must never slow the fleet down: on the hot-path topics it reads BEST_EFFORT,
         so a monitor that falls behind loses samples of its own and the writers neither
         wait for its acknowledgements nor resend to it (a KEEP_ALL batch writer would
         block on a slow reliable reader). Statuses are RELIABLE and TRANSIENT_LOCAL: a
         monitor that starts late still learns every UAV's state; their writer keeps one
         sample per instance, so a slow monitor cannot hold it up either.
         `skylink-monitor echo` reads one UAV's link_kpi with the agents' own reliable
         profile (skylink_link_kpi_reader) through a content filter instead.
         ================================================================================ -->
    <!-- One status per registration: the last one tells the state. -->
    <data_reader profile_name="skylink_registration_status_reader_monitor">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>1</depth>
        </historyQos>
        <resourceLimitsQos>
          <max_samples>10000</max_samples>
          <max_instances>10000</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
          <allocated_samples>16</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>TRANSIENT_LOCAL</kind>
        </durability>
      </qos>
    </data_reader>
    <!-- The latest KPI of each UAV is all a viewer needs. -->
    <data_reader profile_name="skylink_link_kpi_reader_monitor">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>1</depth>
        </historyQos>
        <resourceLimitsQos>
          <max_samples>10000</max_samples>
          <max_instances>10000</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
          <allocated_samples>16</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability>
          <kind>BEST_EFFORT</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
      </qos>
    </data_reader>
    <!-- The latest command of each UAV, for its speed and the command rate. -->
    <data_reader profile_name="skylink_speed_command_reader_monitor">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>1</depth>
        </historyQos>
        <resourceLimitsQos>
          <max_samples>10000</max_samples>
          <max_instances>10000</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
          <allocated_samples>16</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability>
          <kind>BEST_EFFORT</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
      </qos>
    </data_reader>
    <!-- One instance per agent process (batch): no instance bound, as for the batch readers. -->
    <data_reader profile_name="skylink_link_kpi_batch_reader_monitor">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>4</depth>
        </historyQos>
        <resourceLimitsQos>
          <max_samples>0</max_samples>
          <max_instances>0</max_instances>
          <max_samples_per_instance>4</max_samples_per_instance>
          <allocated_samples>16</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability>
          <kind>BEST_EFFORT</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
      </qos>
    </data_reader>
    <!-- As link_kpi_batch. -->
    <data_reader profile_name="skylink_speed_command_batch_reader_monitor">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>4</depth>
        </historyQos>
        <resourceLimitsQos>
          <max_samples>0</max_samples>
          <max_instances>0</max_instances>
          <max_samples_per_instance>4</max_samples_per_instance>
          <allocated_samples>16</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability>
          <kind>BEST_EFFORT</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
      </qos>
    </data_reader>

  </profiles>
</dds>
