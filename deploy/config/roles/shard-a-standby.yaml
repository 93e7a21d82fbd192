# Skylink role "shard", instance shard-a-standby: the hot standby of shard-a.yaml, on another
# host (skylink-netsvc@shard-a-standby reads it as /etc/skylink/shard-a-standby.yaml). It
# follows shard-a's flights without writing anything and takes them over when shard-a's
# participant is gone (docs/dds.md, "Hot standby"). It must share the primary's domain,
# partition and shard_uav_ids, and fly the same scenario (the same --config); the keys not
# set here take the defaults listed in deploy/config/netsvc.yaml, as they do in shard-a.yaml.
service:
  domain_id: 0
  partition: ""
  shard_uav_ids: "1-5000"
  role: standby
  # Flights of agents that keep their commands (--keep-commands) are taken up even when this
  # standby starts after them. Set it on the primary too, so that a restarted primary
  # resumes them.
  resume: true
  udp_only: true
  max_uavs: 5000
  summary_period_s: 10.0
  # The service identity, as shard-a's: a standby writes statuses and KPIs once it takes
  # over, which only the netsvc permissions grant.
  security:
    enabled: true
    identity_ca: /etc/skylink/security/identity_ca.pem
    certificate: /etc/skylink/security/netsvc/cert.pem
    private_key: /etc/skylink/security/netsvc/key.pem
    permissions_ca: /etc/skylink/security/permissions_ca.pem
    governance: /etc/skylink/security/governance.p7s
    permissions: /etc/skylink/security/netsvc/permissions.p7s
