<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Fast DDS participant profile of a graph run (`uam run`, uam_bringup/running/launcher.py sets
  FASTDDS_DEFAULT_PROFILES_FILE to this file unless it is set already).

  The nodes start within about a second of each other. A participant created after another's
  initial announcements have gone out is found only at that participant's next periodic
  announcement, 3 s by default: the graph waited 2-3 s for discovery after its last node was up.
  Announcing every 0.25 s bounds that wait; on this host it is a few hundred bytes per second.
  docs/architecture.md, "Start-up".
-->
<dds xmlns="http://www.eprosima.com">
  <profiles>
    <participant profile_name="uam_graph" is_default_profile="true">
      <rtps>
        <builtin>
          <discovery_config>
            <leaseAnnouncement>
              <sec>0</sec>
              <nanosec>250000000</nanosec>
            </leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
