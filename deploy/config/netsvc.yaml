# skylink-netsvc service configuration (--service-config deploy/config/netsvc.yaml).
#
# The models (network, link, power) come from the scenario file (--config, default: the
# embedded paper scenario); the missions come from the agents' registrations. This file holds
# only the `service:` section. Every key is optional (missing keys keep the defaults shown);
# unknown keys are errors. Most keys also have a command-line flag, which overrides this file:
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
  # primary: answers registrations and publishes KPIs from the start.
  # standby: joins the same domain and shard, follows every registration and command and
  #          flies the same missions without writing anything; when no other service speaks
  #          for the shard any more (the primary's participant lease, 5 s in
  #          skylink_qos.xml, ran out), it takes every flight over where it is. A primary
  #          restarted while the standby speaks stays unheard until the standby is gone.
  #          Flag: --standby. docs/dds.md "Hot standby".
  role: primary

  # true: the speed_command reader asks for the agents' kept command histories
  #       (TRANSIENT_LOCAL), so a restarted service, or a standby that starts late, flies
  #       every live flight again to where it is instead of losing it. The agents must keep
  #       their commands (skylink-agent --keep-commands): a VOLATILE command writer does not
  #       match this reader. The service then talks UDPv4 only, as with udp_only: a
  #       service restarted after a crash cannot take over the dead one's shared-memory
  #       port (Fast DDS 2.9). Off by default: it costs throughput at 10,000 UAVs
  #       (docs/performance.md). Flag: --resume. docs/dds.md "When the service restarts".
  resume: false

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

  # Prometheus metrics on ADDRESS:PORT/metrics (GET): UAVs by state, registrations, rejections
  # and dropped commands by reason, KPIs, missions, the segment compute time and the loop
  # latency as histograms, the shard's uav_ids (docs/deploy.md, "Metrics"). "" = none.
  # Port 0 takes any free one (the log says which). Bind to 127.0.0.1 unless the scraper
  # runs on another host: the endpoint has no authentication. Flag: --metrics.
  metrics_listen: ""

  # Bounds on one registration; one over a bound is refused with REASON_INVALID_FIELD naming
  # the registration field to change, its value and the range this service allows.
  #
  # The trajectory is built at registration and held for the whole flight, ~40 bytes a vertex.
  # A path of waypoints has its points; the random-direction path is counted by its bound,
  # 4 + path_length_m * (3 / leg_length_m + 1 / W + 1 / H) in the scenario's W x H area
  # (legs, and the reflections or cuts at the area edge). 4096 (~160 KiB) is 4 times the
  # protocol's 1024 waypoints; the paper's mission counts 38, the longest skylink-stress
  # mission (10,000 segments of 50 m) 1671, and 4096 allows 1,228 km at the paper's 1 km
  # legs. Allowed [16, 1000000]. No flag.
  max_path_vertices: 4096

  # Link samples of one segment, (path / segments) / sample_spacing_m: a segment is computed
  # at once on one worker, so this bounds the time one command holds a worker, and the
  # service's stop. A sample costs ~0.2 us through the radio map and up to ~90 us with the exact
  # model at the lowest altitudes, so 5000 (100 times the paper's 50) is at most ~0.45 s per
  # segment. Allowed [1, 1000000]. No flag.
  max_segment_samples: 5000

  # With the scenario's radio_map.enabled: the altitudes served. Each has a radio map, built
  # (or read from radio_map.cache_dir) when the service starts, ~40 s and 83 MB each for
  # the paper's area at 5 m; a registration at any other altitude_m is refused. [] = the
  # scenario's uav.altitude_m only. At most 16, each in (22.5, 300], none twice. Without the
  # radio map this is ignored: the exact model serves every altitude. No flag.
  altitudes_m: []

  # Bounds over all live UAVs together. The live UAVs one DDS participant (one agent process)
  # may hold; one more from it is refused with REASON_CAPACITY naming this key, while other
  # participants still fly: no participant can take the whole of max_uavs. 0 = max_uavs (no
  # quota). Allowed [0, max_uavs]. No flag.
  max_uavs_per_participant: 0

  # The trajectory vertices (see max_path_vertices) of all live missions together: their
  # memory, ~40 bytes a vertex. 10000000 (~400 MB) holds 26 full fleets of the paper's
  # missions. One more is refused with REASON_CAPACITY naming this key. 0 = no bound. Allowed
  # [0, 1000000000]. No flag.
  max_live_path_vertices: 10000000

  # Who may register which uav_ids: a map identity -> ids or ranges, e.g.
  #   uav_id_owners:
  #     fleet-a: "1-5000"
  #     fleet-b: "5001-10000,20000"
  # The identity is the name the registering participant announces (skylink-agent
  # --identity). With a map, a registration of a uav_id by any other identity, or of a uav_id
  # listed for none, is refused with REASON_NOT_ALLOCATED naming the owner; no id may be
  # listed twice. Without DDS Security any participant can announce any name: this keeps
  # careless participants off each other's ids (a second fleet, a wrong launcher), not
  # hostile ones (docs/dds.md, "Threat model"). {} = anyone may register any uav_id, first
  # come first served. No flag.
  uav_id_owners: {}

  # DDS Security (OMG DDS Security 1.1 with Fast DDS's builtin plugins: PKI-DH
  # authentication, permissions access control, AES-GCM-GMAC payload encryption;
  # docs/dds.md, "Security"). On in every deployment file; off (false, the program's default)
  # for a localhost run such as the README's main job, which says so when it starts. When
  # enabled, all six files are checked at start: a missing, unreadable, expired or mismatched
  # file is refused naming the key and the file, never a service that joins unprotected.
  # scripts/make-pki.sh makes them (its --out folder copied to /etc/skylink/security); the
  # service uses the identity netsvc. Flag: --security-dir DIR [--security-identity NAME]
  # (the files of a make-pki.sh folder; enables security).
  security:
    enabled: true
    # PEM: the CA every participant's certificate chains to.
    identity_ca: /etc/skylink/security/identity_ca.pem
    # PEM: this service's identity certificate and its (unencrypted) key.
    certificate: /etc/skylink/security/netsvc/cert.pem
    private_key: /etc/skylink/security/netsvc/key.pem
    # PEM: the CA that signs the governance and every permissions document.
    permissions_ca: /etc/skylink/security/permissions_ca.pem
    # S/MIME-signed governance: what is protected, and how (deploy/security/governance.xml).
    governance: /etc/skylink/security/governance.p7s
    # S/MIME-signed permissions of the identity netsvc: publish link_kpi and
    # registration_status, subscribe registration and speed_command.
    permissions: /etc/skylink/security/netsvc/permissions.p7s
