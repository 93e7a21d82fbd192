# skylink-netsvc service configuration (--service-config deploy/config/netsvc.yaml).
#
# The models (network, link, power) come from the scenario file (--config, default: the
# embedded paper scenario); the missions come from the agents' registrations. This file holds
# only the `service:` section. Every key is optional (missing keys keep the defaults shown);
# unknown keys are errors. Each key also has a command-line flag, which overrides this file:
# skylink-netsvc --help lists them. A bad value is refused with its field, value and allowed
# range, never clamped.
service:
  # DDS domain id. 0-232 with Fast DDS's default port mapping. Flag: --domain.
  domain_id: 0

  # Fast DDS QoS profiles XML (deploy/config/skylink_qos.xml or a copy). "" = the copy
  # compiled into the program. Must be a readable file when set. Flag: --qos-file.
  qos_file: ""

  # DDS partition of the service's publisher and subscriber; agents must use the same one.
  # "" = the default partition. Flag: --partition.
  partition: ""

  # The uav_ids this instance serves: comma-separated ids or ranges first-last, e.g.
  # "1-5000" or "1-100,200". "" = every id. Shards of one fleet split the ids between them
  # and each UAV is served by exactly one; agents need no change (docs/dds.md, "Shards").
  # At most 100 ranges. Flag: --shard.
  shard_uav_ids: ""

  # true: UDPv4 only, no shared-memory transport, as between hosts. Needed where processes
  # share /dev/shm but not a network (network namespaces); agents use --udp-only too. With
  # ROS_DISCOVERY_SERVER=host:port in the environment Fast DDS discovers through that
  # Discovery Server instead of multicast (docs/deploy.md). Flag: --udp-only.
  udp_only: false

  # lockstep: a segment is flown and its LinkKpi published as soon as its command arrives
  #           (simulated time runs as fast as the machine allows).
  # realtime: the LinkKpi is published duration_s * time_scale seconds (wall clock) after the
  #           command arrived. Flag: --clock.
  clock: lockstep

  # realtime only: wall seconds per simulated second; 1 = real time, 0.1 = ten times faster.
  # Allowed (0, 1e6]. Flag: --time-scale.
  time_scale: 1.0

  # A registered or flying UAV whose agent sends no valid command for this long after the
  # service's last RegistrationStatus or LinkKpi expires (REASON_EXPIRED) and its instances are
  # disposed. Allowed (0, 86400] s. Flag: --command-deadline.
  command_deadline_s: 10.0

  # Finished UAVs (done, failed, expired) keep their status and KPI instances this long, so
  # the agent reads the last samples, then they are disposed. Allowed [0, 86400] s.
  # Flag: --done-linger.
  done_linger_s: 5.0

  # Threads that fly segments. 0 = one per core. Allowed [0, 1024]. Flag: --workers.
  worker_threads: 0

  # Live UAVs (registered or flying) at most; one more is refused with REASON_CAPACITY. The
  # DDS endpoints of the service are sized for twice this many instances. Allowed
  # [1, 1000000]. Flag: --max-uavs.
  max_uavs: 10000

  # Period of the one-line summary (UAVs by state, KPIs/s, commands/s, p50/p99 loop latency,
  # dropped commands by reason). 0 = no summary. Allowed [0, 86400] s. Flag: --summary-period.
  summary_period_s: 5.0
