#!/usr/bin/env bash
# keystore.sh: a DDS Security keystore for the system, in SROS2's layout, with openssl only.
#
#   launch_scripts/keystore.sh init DIR [--ns NS] [--ca CADIR] [--days N] [--bench]
#       (--ns: every permission names its topics under NS, as a run with --ns NS uses them;
#       recorded in DIR/public/namespace; --ca: the CA of CADIR instead of one of DIR's own,
#       made there if CADIR has none: keystores sharing it authenticate each other, each still
#       permitted only its own namespace's topics and the fleet's shared ones, as the UAVs of a
#       shared room need; the path is recorded in DIR/private/ca_dir, add and rotate use it)
#   launch_scripts/keystore.sh init DIR --fleet NS,NS,... --ca CADIR [--days N]
#       the fleet's own identities, under the fleet's CA: operator_sim (the one supervisor,
#       operator_sim --fleet), gui (gui --fleet) and the operator station (supervision_router,
#       with xsens_driver, myo_driver and haptic_driver at the station's names), each permitted
#       what its node declares in every namespace listed; subjects CN=/fleet/NAME
#       a CA (identity and permissions CA in one, as SROS2 makes it), the governance (signed;
#       governance.p7s: authentication and access control; governance_encrypted.p7s: payloads and
#       metadata encrypted too), and one enclave per node of the system (the components, the
#       drivers, mission_monitor), the recorder, the GUI and the launch script's own (take-off and
#       landing requests to a real drone), each permitted exactly the DDS topics its
#       node declares (install/bin/bilateral_ports --dds-topics NODE): DIR/enclaves/<name>/
#       {cert.pem, key.pem, identity_ca.cert.pem, permissions_ca.cert.pem, governance.p7s,
#       governance_encrypted.p7s, permissions.xml, permissions.p7s}; --bench adds the two
#       identities of install/bin/bench_latency (never deploy those: they may publish the state)
#   launch_scripts/keystore.sh add DIR NAME [--publish T,...] [--subscribe T,...] [--ns NS] [--days N]
#       one more identity (a ROS 2 tool, a GUI on another machine): ROS topic names (/uav/state)
#       or DDS names (rt/..., rq/..., rr/..., ros_discovery_info; * and ? match as in fnmatch);
#       it may always read and write ros_discovery_info (the ROS 2 graph)
#   launch_scripts/keystore.sh verify DIR
#       every enclave's files checked with openssl: names the first file that fails and why (exit 1)
#   launch_scripts/keystore.sh rotate DIR [NAME ...] [--days N]
#       new keys and certificates (and freshly signed permissions) for the named enclaves, or all
#
# Validity: certificates and permissions are valid from 2000-01-01 (a UAV computer without a
# real-time clock may boot with an old date; it must still not boot before 2000) for N days from
# today (default 3650). Permissions' dates are local time, as Fast DDS reads them.
# The private CA key stays in DIR/private: deploy only DIR/enclaves/<name> to a machine.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
bin="${BILATERAL_BIN:-$here/../install/bin}"

die() { echo "keystore.sh: $*" >&2; exit 2; }
usage() { sed -n '2,/^set -euo/p' "$0" | sed '$d' | sed 's/^# \{0,1\}//'; }

command -v openssl >/dev/null || die "openssl is not installed (apt-get install openssl)"
[ $# -ge 1 ] || { usage; exit 2; }
cmd="$1"; shift
case "$cmd" in -h|--help|help) usage; exit 0 ;; esac
[ $# -ge 1 ] || die "$cmd needs a keystore directory"
ks="$1"; shift

ns="" days=3650 publish="" subscribe="" names=() bench=0 ca_dir="" fleet=""
parse_opts() {
  while [ $# -gt 0 ]; do
    case "$1" in
      --ns) ns="${2:?--ns needs a namespace}"; shift ;;
      --days) days="${2:?--days needs a number}"; shift ;;
      --ca) ca_dir="${2:?--ca needs a folder}"; shift ;;
      --fleet) fleet="${2:?--fleet needs namespaces}"; shift ;;
      --publish) publish="${2?--publish needs topics}"; shift ;;
      --subscribe) subscribe="${2?--subscribe needs topics}"; shift ;;
      --bench) bench=1 ;;
      -*) die "unknown option '$1'" ;;
      *) names+=("$1") ;;
    esac
    shift
  done
  [[ "$days" =~ ^[0-9]+$ ]] && [ "$days" -ge 1 ] || die "--days needs a positive integer"
}

start_date="20000101000000Z"
not_before="2000-01-01T00:00:00"
not_after() { date -d "+$days days" +%Y-%m-%dT%H:%M:%S; }

# The CA's folder: the keystore's own, or the one init --ca recorded.
ca_home() { if [ -f "$ks/private/ca_dir" ]; then cat "$ks/private/ca_dir"; else echo "$ks"; fi; }
ca_key() { echo "$(ca_home)/private/ca.key.pem"; }
ca_cert() { echo "$(ca_home)/public/ca.cert.pem"; }
make_ca() {  # make_ca DIR: a new CA key and self-signed certificate in DIR/private, DIR/public
  mkdir -p "$1/public" "$1/private"
  chmod 700 "$1/private"
  openssl ecparam -name prime256v1 -genkey -noout -out "$1/private/ca.key.pem" 2>/dev/null
  chmod 600 "$1/private/ca.key.pem"
  openssl req -new -x509 -key "$1/private/ca.key.pem" -subj "/CN=bilateral keystore CA" -days "$days" \
    -out "$1/public/ca.cert.pem" -set_serial 1 2>/dev/null || die "cannot make the CA"
}

# openssl ca with a throw-away configuration: certificates dated from $start_date.
sign_cert() {  # sign_cert CSR OUT SUBJECT
  local csr="$1" out="$2" subj="$3" db
  db="$(ca_home)/private/ca_db"  # with the CA: keystores sharing a CA share its serial numbers
  mkdir -p "$db"
  [ -f "$db/index.txt" ] || : > "$db/index.txt"
  [ -f "$db/serial" ] || echo 1000 > "$db/serial"
  local end
  end="$(date -u -d "+$days days" +%Y%m%d%H%M%SZ)"
  cat > "$db/ca.cnf" <<EOF
[ ca ]
default_ca = local
[ local ]
database = $db/index.txt
serial = $db/serial
new_certs_dir = $db
default_md = sha256
policy = any
unique_subject = no
copy_extensions = none
[ any ]
commonName = supplied
EOF
  openssl ca -batch -notext -config "$db/ca.cnf" -cert "$(ca_cert)" -keyfile "$(ca_key)" -in "$csr" -out "$out" \
    -startdate "$start_date" -enddate "$end" -subj "$subj" >/dev/null 2>"$db/last_error" ||
    die "openssl ca failed for $subj: $(cat "$db/last_error")"
}

smime_sign() {  # smime_sign IN OUT
  openssl smime -sign -text -in "$1" -out "$2" -signer "$(ca_cert)" -inkey "$(ca_key)" ||
    die "cannot sign $1"
}

governance_xml() {  # governance_xml PROTECTION (NONE | ENCRYPT)
  cat <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>0</min><max>230</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>$1</discovery_protection_kind>
      <liveliness_protection_kind>$1</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>$([ "$1" = NONE ] && echo false || echo true)</enable_discovery_protection>
          <enable_liveliness_protection>false</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>$1</metadata_protection_kind>
          <data_protection_kind>$1</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
EOF
}

# A ROS topic (/uav/state) as its DDS name in the namespace; DDS names stay as they are.
dds_name() {
  case "$1" in
    rt/*|rq/*|rr/*|ros_discovery_info) echo "$1" ;;
    /*) echo "rt${ns:+/${ns#/}}$1" ;;
    *) die "'$1' is neither a ROS topic (/name) nor a DDS topic (rt/..., rq/..., rr/...)" ;;
  esac
}

# The identity's subject, SROS2's enclave path: /NAME, or /NS/NAME in a keystore made for
# namespace NS. Distinct per namespace so that, where keystores share a CA (init --ca), one
# UAV's identity cannot present another UAV's permissions document as its own (a document is
# matched to an identity by its subject, and it travels in the clear in the handshake).
subject_path() {  # subject_path NAME
  local kns
  kns="$(cat "$ks/public/subject_prefix" 2>/dev/null || cat "$ks/public/namespace" 2>/dev/null || true)"
  echo "${kns%/}/$1"
}

permissions_xml() {  # permissions_xml NAME PUBLISH_LINES SUBSCRIBE_LINES
  local name t
  name="$(subject_path "$1")"
  name="${name#/}"
  echo '<?xml version="1.0" encoding="UTF-8"?>'
  echo '<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"'
  echo '     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">'
  echo '  <permissions>'
  echo "    <grant name=\"/$name\">"
  echo "      <subject_name>CN=/$name</subject_name>"
  echo "      <validity><not_before>$not_before</not_before><not_after>$(not_after)</not_after></validity>"
  echo '      <allow_rule>'
  echo '        <domains><id_range><min>0</min><max>230</max></id_range></domains>'
  if [ -n "$2" ]; then
    echo '        <publish><topics>'
    while read -r t; do [ -n "$t" ] && echo "          <topic>$t</topic>"; done <<< "$2"
    echo '        </topics></publish>'
  fi
  if [ -n "$3" ]; then
    echo '        <subscribe><topics>'
    while read -r t; do [ -n "$t" ] && echo "          <topic>$t</topic>"; done <<< "$3"
    echo '        </topics></subscribe>'
  fi
  echo '      </allow_rule>'
  echo '      <default>DENY</default>'
  echo '    </grant>'
  echo '  </permissions>'
  echo '</dds>'
}

issue_identity() {  # issue_identity NAME: key and certificate CN=/NAME (CN=/NS/NAME: subject_path)
  local name="$1" dir="$ks/enclaves/$1" cn
  cn="$(subject_path "$1" | sed 's|/|\\/|g')"
  mkdir -p "$dir"
  openssl ecparam -name prime256v1 -genkey -noout -out "$dir/key.pem" 2>/dev/null || die "cannot make a key for $name"
  chmod 600 "$dir/key.pem"
  openssl req -new -key "$dir/key.pem" -subj "/CN=$cn" -out "$dir/req.csr" 2>/dev/null || die "cannot make a CSR"
  sign_cert "$dir/req.csr" "$dir/cert.pem" "/CN=$cn"
  rm -f "$dir/req.csr"
  cp "$(ca_cert)" "$dir/identity_ca.cert.pem"
  cp "$(ca_cert)" "$dir/permissions_ca.cert.pem"
  cp "$ks/enclaves/governance.p7s" "$ks/enclaves/governance_encrypted.p7s" "$dir/"
}

grant() {  # grant NAME PUBLISH_LINES SUBSCRIBE_LINES
  local dir="$ks/enclaves/$1"
  permissions_xml "$1" "$2" "$3" > "$dir/permissions.xml"
  # The grant's lists, kept beside it for rotate.
  printf '%s\n' "$2" > "$dir/.publish"
  printf '%s\n' "$3" > "$dir/.subscribe"
  smime_sign "$dir/permissions.xml" "$dir/permissions.p7s"
}

node_grants() {  # node_grants NODE -> publish and subscribe lines from the node's declaration
  "$bin/bilateral_ports" --dds-topics "$1" ${ns:+--ns "$ns"} ||
    die "no declaration for '$1' (is $bin/bilateral_ports built?)"
}

case "$cmd" in
  init)
    parse_opts "$@"
    [ ! -e "$ks/enclaves" ] || die "$ks already holds a keystore (use add or rotate)"
    if [ -n "$fleet" ]; then
      [ -z "$ns" ] || die "--fleet excludes --ns (it lists the namespaces)"
      [ -n "$ca_dir" ] || die "--fleet needs --ca (the CA the UAVs' keystores share)"
    fi
    [ -x "$bin/bilateral_ports" ] || die "$bin/bilateral_ports not found: build first (launch_scripts/setup.sh)"
    mkdir -p "$ks/public" "$ks/private" "$ks/enclaves"
    chmod 700 "$ks/private"
    if [ -n "$ca_dir" ]; then
      mkdir -p "$ca_dir" || die "cannot create $ca_dir"
      ca_dir="$(cd "$ca_dir" && pwd)"
      [ -f "$ca_dir/private/ca.key.pem" ] || make_ca "$ca_dir"
      [ -f "$ca_dir/public/ca.cert.pem" ] || die "$ca_dir has a CA key but no public/ca.cert.pem"
      echo "$ca_dir" > "$ks/private/ca_dir"
      cp "$(ca_cert)" "$ks/public/ca.cert.pem"
    else
      make_ca "$ks"
    fi
    cp "$(ca_cert)" "$ks/public/identity_ca.cert.pem"
    cp "$(ca_cert)" "$ks/public/permissions_ca.cert.pem"
    # The namespace its permissions name (run_scenario.sh --ns checks it): one line, "" for none.
    echo "$ns" > "$ks/public/namespace"
    governance_xml NONE > "$ks/enclaves/governance.xml"
    governance_xml ENCRYPT > "$ks/enclaves/governance_encrypted.xml"
    smime_sign "$ks/enclaves/governance.xml" "$ks/enclaves/governance.p7s"
    smime_sign "$ks/enclaves/governance_encrypted.xml" "$ks/enclaves/governance_encrypted.p7s"
    if [ -n "$fleet" ]; then  # the fleet's supervisor and GUI, permitted in every namespace
      echo "/fleet" > "$ks/public/subject_prefix"
      op_pub="" op_sub="" gui_pub="" gui_sub=""
      IFS=',' read -r -a fleet_list <<< "$fleet"
      # Its participant has no namespace of its own (its node-level topics, parameter_events),
      # and a node in every namespace.
      g="$(ns="" node_grants operator_sim)"
      op_pub="$(sed -n 's/^publish //p' <<< "$g")"$'\n'
      op_sub="$(sed -n 's/^subscribe //p' <<< "$g")"$'\n'
      # The operator station (supervision_router): its own node at the station's names, a relay
      # node in every namespace.
      g="$(ns="" node_grants supervision_router)"
      st_pub="$(sed -n 's/^publish //p' <<< "$g")"$'\n'
      st_sub="$(sed -n 's/^subscribe //p' <<< "$g")"$'\n'
      for n in "${fleet_list[@]}"; do
        [[ "$n" =~ ^/[A-Za-z_][A-Za-z0-9_]*$ ]] || die "--fleet: '$n' is not a namespace (/uav1)"
        g="$(ns="$n" node_grants operator_sim)"
        op_pub+="$(sed -n 's/^publish //p' <<< "$g")"$'\n'
        op_sub+="$(sed -n 's/^subscribe //p' <<< "$g")"$'\n'
        g="$(ns="$n" node_grants supervision_relay)"
        st_pub+="$(sed -n 's/^publish //p' <<< "$g")"$'\n'
        st_sub+="$(sed -n 's/^subscribe //p' <<< "$g")"$'\n'
        for t in /operator/select_target /operator/gesture; do gui_pub+="$(ns="$n" dds_name "$t")"$'\n'; done
        for t in /uav/state /uav/path /uav/setpoint /uav/safety_distance /uav/target /uav/warning; do
          gui_sub+="$(ns="$n" dds_name "$t")"$'\n'
        done
      done
      issue_identity operator_sim
      grant operator_sim "$(sort -u <<< "$op_pub" | sed '/^$/d')" "$(sort -u <<< "$op_sub" | sed '/^$/d')"
      issue_identity supervision_router
      grant supervision_router "$(sort -u <<< "$st_pub" | sed '/^$/d')" "$(sort -u <<< "$st_sub" | sed '/^$/d')"
      # The station's devices, as for one UAV without a namespace: the suit, the Myo, the armband.
      for d in xsens_driver myo_driver haptic_driver; do
        g="$(ns="" node_grants "$d")"
        issue_identity "$d"
        grant "$d" "$(sed -n 's/^publish //p' <<< "$g")" "$(sed -n 's/^subscribe //p' <<< "$g")"
      done
      # The GUI follows the station's choice and asks it for a UAV (keys 1-9).
      gui_pub+="$(dds_name /operator/supervise)"$'\n'
      gui_sub+="$(dds_name /operator/supervised)"$'\n'
      issue_identity gui
      grant gui "$(printf 'ros_discovery_info\n%s' "$gui_pub" | sed '/^$/d')" \
        "$(printf 'ros_discovery_info\n%s' "$gui_sub" | sed '/^$/d')"
      echo "keystore.sh: $ks: the fleet's operator_sim, gui, supervision_router, xsens_driver, myo_driver and haptic_driver for ${#fleet_list[@]} namespace(s) ($fleet)"
      exit 0
    fi
    nodes="$("$bin/bilateral_ports" | sed -n 's/^{"node":"\([^"]*\)".*/\1/p')"
    [ -n "$nodes" ] || die "bilateral_ports listed no nodes"
    for n in $nodes; do
      g="$(node_grants "$n")"
      issue_identity "$n"
      grant "$n" "$(sed -n 's/^publish //p' <<< "$g")" "$(sed -n 's/^subscribe //p' <<< "$g")"
    done
    # The recorder reads every topic of the contract; the launch script asks the real drone to
    # take off and land once the mocap state arrives.
    issue_identity recorder
    grant recorder "ros_discovery_info" "$(printf 'rt%s/*\nros_discovery_info' "${ns:+/${ns#/}}")"
    # The operator GUI (run_scenario.sh --gui): the scene, clicks and gestures.
    issue_identity gui
    grant gui "$(printf 'ros_discovery_info\n%s\n%s' "$(dds_name /operator/select_target)" "$(dds_name /operator/gesture)")" \
      "$(printf 'ros_discovery_info'; for t in /uav/state /uav/path /uav/setpoint /uav/safety_distance /uav/target /uav/warning; do printf '\n%s' "$(dds_name $t)"; done)"
    issue_identity run_scenario
    grant run_scenario "$(printf 'ros_discovery_info\n%s' "$(dds_name /uav/flight_command)")" \
      "$(printf 'ros_discovery_info\n%s\n%s' "$(dds_name /uav/state)" "$(dds_name /uav/drone_status)")"
    echo "keystore.sh: $ks: CA, governance and $(($(wc -w <<< "$nodes") + 3)) enclaves ($(echo $nodes) recorder gui run_scenario)"
    if [ "$bench" = 1 ]; then
      "$0" add "$ks" bench_latency --publish /uav/state,/uav/target,/uav/safety_distance,/bench/ping \
        --subscribe /uav/cmd_vel,/uav/path,/uav/setpoint,/bench/pong
      "$0" add "$ks" bench_latency_echo --publish /bench/pong --subscribe /bench/ping
    fi
    ;;
  add)
    parse_opts "$@"
    [ -z "$ca_dir" ] || die "--ca is an option of init (a keystore's CA is chosen when it is made)"
    [ -z "$fleet" ] || die "--fleet is an option of init"
    [ "${#names[@]}" -eq 1 ] || die "add needs one NAME"
    name="${names[0]#/}"
    [[ "$name" =~ ^[A-Za-z_][A-Za-z0-9_]*$ ]] || die "'$name' is not a node name (letters, digits, _)"
    [ -f "$(ca_key)" ] || die "$ks has no CA (init first)"
    [ ! -e "$ks/enclaves/$name" ] || die "$ks/enclaves/$name exists (use rotate)"
    pub="ros_discovery_info" sub="ros_discovery_info"
    IFS=',' read -r -a list <<< "$publish"
    for t in "${list[@]}"; do [ -n "$t" ] && pub+=$'\n'"$(dds_name "$t")"; done
    IFS=',' read -r -a list <<< "$subscribe"
    for t in "${list[@]}"; do [ -n "$t" ] && sub+=$'\n'"$(dds_name "$t")"; done
    issue_identity "$name"
    grant "$name" "$pub" "$sub"
    echo "keystore.sh: $ks/enclaves/$name"
    ;;
  verify)
    parse_opts "$@"
    [ -z "$ca_dir" ] || die "--ca is an option of init (a keystore's CA is chosen when it is made)"
    [ -z "$fleet" ] || die "--fleet is an option of init"
    [ -d "$ks/enclaves" ] || die "$ks is not a keystore (no enclaves/)"
    bad=0 count=0
    for dir in "$ks"/enclaves/*/; do
      dir="${dir%/}" name="$(basename "$dir")"
      count=$((count + 1))
      fail() { echo "FAIL $name: $*"; bad=1; }
      for f in cert.pem key.pem identity_ca.cert.pem permissions_ca.cert.pem governance.p7s governance_encrypted.p7s permissions.p7s; do
        [ -f "$dir/$f" ] || { fail "$dir/$f: missing"; continue 2; }
      done
      out="$(openssl verify -CAfile "$dir/identity_ca.cert.pem" "$dir/cert.pem" 2>&1)" ||
        { fail "$dir/cert.pem: $(tail -1 <<< "$out")"; continue; }
      [ "$(openssl pkey -in "$dir/key.pem" -pubout 2>/dev/null)" = "$(openssl x509 -in "$dir/cert.pem" -pubkey -noout)" ] ||
        { fail "$dir/key.pem: not the key of cert.pem"; continue; }
      for p7 in governance.p7s governance_encrypted.p7s permissions.p7s; do
        out="$(openssl smime -verify -in "$dir/$p7" -CAfile "$dir/permissions_ca.cert.pem" -out /dev/null 2>&1)" ||
          { fail "$dir/$p7: signature does not verify ($(head -1 <<< "$out"))"; continue 2; }
      done
      subject="$(openssl x509 -in "$dir/cert.pem" -noout -subject -nameopt RFC2253 | sed 's/^subject=//')"
      granted="$(openssl smime -verify -in "$dir/permissions.p7s" -CAfile "$dir/permissions_ca.cert.pem" 2>/dev/null |
        sed -n 's:.*<subject_name>\(.*\)</subject_name>.*:\1:p')"
      [ "$granted" = "$subject" ] || { fail "$dir/permissions.p7s: granted to '$granted', not to '$subject'"; continue; }
      echo "ok   $name ($subject)"
    done
    [ "$count" -gt 0 ] || die "$ks has no enclaves"
    exit "$bad"
    ;;
  rotate)
    parse_opts "$@"
    [ -z "$ca_dir" ] || die "--ca is an option of init (a keystore's CA is chosen when it is made)"
    [ -z "$fleet" ] || die "--fleet is an option of init"
    [ -f "$(ca_key)" ] || die "$ks has no CA"
    [ "${#names[@]}" -gt 0 ] || for dir in "$ks"/enclaves/*/; do names+=("$(basename "$dir")"); done
    for name in "${names[@]}"; do
      name="${name#/}" dir="$ks/enclaves/${name#/}"
      [ -f "$dir/.publish" ] || die "$dir is not an enclave of this keystore"
      pub="$(cat "$dir/.publish")" sub="$(cat "$dir/.subscribe")"
      issue_identity "$name"
      grant "$name" "$pub" "$sub"
      echo "keystore.sh: rotated $name"
    done
    ;;
  *) die "unknown command '$cmd' (init, add, verify, rotate; see --help)" ;;
esac
