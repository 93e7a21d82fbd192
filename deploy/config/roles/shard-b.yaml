# Skylink role "shard", instance shard-b: one skylink-netsvc serving the uav_ids 5001-10000 of a
# fleet of 10,000 (shard-a.yaml: 1-5000). Read with --service-config (skylink-launch.sh shard
# --service-config shard-b.yaml; as /etc/skylink/shard-b.yaml by skylink-netsvc@shard-b).
# Only the service section; the scenario (network, link and power models) comes from
# --config, the same file on every shard. Every key is optional (deploy/config/netsvc.yaml
# lists them all with their defaults); unknown keys and bad values are refused at start.
# Security is on (the last key), so there is no Discovery Server: Fast DDS 2.9 cannot
# authenticate through one (discovery.env); the shards and agents find each other by simple
# discovery, or by initial peers in the QoS profile (qos_file; docs/deploy.md, "Security").
service:
  # DDS domain; the same on every shard and agent of the fleet. 0-232.
  domain_id: 0

  # DDS partition; agents must use the same one. "" = the default partition.
  partition: ""

  # The uav_ids this shard serves. Shards of one fleet must not overlap (a UAV in two shards
  # is accepted and flown by both, and its agent gets two answers to every step), and
  # together they must cover every agent's ids (a UAV in no shard is never answered: its
  # agent times out).
  shard_uav_ids: "5001-10000"

  # UDPv4 only, no shared memory: the agents run on other hosts. With shared memory on, a
  # shard and an agent on one host would talk through /dev/shm.
  udp_only: true

  # Live UAVs at most; one more is refused with REASON_CAPACITY. The shard's share of the
  # fleet: 5000 ids.
  max_uavs: 5000

  # A UAV whose agent sends no valid command for this long expires, s.
  command_deadline_s: 10.0

  # Finished UAVs keep their status and KPI instances this long, so the agent reads them, s.
  done_linger_s: 5.0

  # Threads that fly segments; 0 = one per core.
  worker_threads: 0

  # Period of the one-line summary in the log, s; 0 = none.
  summary_period_s: 10.0

  # DDS Security: only participants with a certificate of the fleet's identity CA take part,
  # each only in its role, every payload encrypted (netsvc.yaml documents the keys). The
  # folder is scripts/make-pki.sh's output, copied to every host.
  security:
    enabled: true
    identity_ca: /etc/skylink/security/identity_ca.pem
    certificate: /etc/skylink/security/netsvc/cert.pem
    private_key: /etc/skylink/security/netsvc/key.pem
    permissions_ca: /etc/skylink/security/permissions_ca.pem
    governance: /etc/skylink/security/governance.p7s
    permissions: /etc/skylink/security/netsvc/permissions.p7s
