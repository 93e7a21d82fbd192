<?xml version="1.0" encoding="UTF-8"?>
<!-- Skylink governance (OMG DDS Security 1.1, 9.4.1.2): every participant authenticated,
     every Skylink topic access-controlled and (profiles encrypt, strict and fast) its
     payload encrypted. scripts/make-pki.sh fills in the protection kinds of its --profile
     and signs the result with the permissions CA (S/MIME) into governance.p7s; Fast DDS
     reads only the signed copy. docs/dds.md, "Security", says what each setting protects
     against. -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains>
        <id_range><min>@DOMAIN_MIN@</min><max>@DOMAIN_MAX@</max></id_range>
      </domains>
      <!-- A participant without a certificate from the identity CA takes no part. -->
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <!-- A participant needs a permissions grant for the domain to join it. -->
      <enable_join_access_control>true</enable_join_access_control>
      <!-- The builtin discovery topics (which endpoints exist, on which topics) are
           encrypted: an eavesdropper cannot list the fleet's endpoints. -->
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <!-- Liveliness messages are encrypted: nobody can keep a dead writer alive. -->
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <!-- Every RTPS message carries message authentication codes: a forged or replayed
           datagram (heartbeat, acknack, gap, data) is dropped. SIGN in make-pki.sh's
           profiles encrypt, strict and sign; NONE in fast. -->
      <rtps_protection_kind>@RTPS_PROTECTION@</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>skylink/*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <!-- Only participants whose permissions grant it may read / write a topic. -->
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <!-- Each submessage (writer GUID, sequence numbers, the key hash) signed for each
               of its readers: NONE in the default profile (the RTPS message is signed as a
               whole), SIGN in make-pki.sh's strict profile (origin authentication, at about
               1/8 of the throughput with Fast DDS 2.9: docs/performance.md). -->
          <metadata_protection_kind>@METADATA_PROTECTION@</metadata_protection_kind>
          <!-- The serialized sample itself: KPIs, commands, registrations. -->
          <data_protection_kind>@DATA_PROTECTION@</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
