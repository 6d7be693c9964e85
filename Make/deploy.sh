#!/usr/bin/env bash
# Builds the robot code for a NAO, stages what the robot needs and copies it over.
#
#   Make/deploy.sh v4|v6 ADDRESS [options]   build, stage, rsync to nao@ADDRESS:, (v6) restart the service
#   Make/deploy.sh v4|v6 --stage DIR         build and stage into DIR, then stop
#   Make/deploy.sh v4|v6 [ADDRESS] --dry-run build and stage, then show what would be copied
#
# Options:
#   --location L   the location whose learned background model goes along
#                  (Config/Locations/L/backgroundModel.json, if there is one); default Default
#   --robot R      Config/Robots/R (default: V6 on a v6, Default on a v4)
#   --scenario S   Config/Scenarios/S (default: Default)
#   --user U       the robot's user (default: nao)
#   --no-build     stage the binaries already in Build/nao-<version>
#
# What lands on the robot, in the user's home:
#   bin/tessera, bin/replay       statically linked for the robot's processor
#   Config/                       the configuration, settings.json naming robot, location, scenario;
#                                 no other location's background model
#   .config/systemd/user/tessera.service   (v6) the systemd user service that runs bin/tessera
# bin/ and Config/ are mirrored (files gone here go there too), except the background
# models: a model the robot has learned since (newer than the one sent) is kept.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

usage() { awk 'NR > 1 && !/^#/ { exit } NR > 1 { sub(/^# ?/, ""); print }' "${BASH_SOURCE[0]}" >&2; exit 2; }

version="${1:-}"
case "$version" in v4|v6) shift ;; *) usage ;; esac
address="" stage="" stage_only=0 dry_run=0 build=1 location=Default scenario=Default user=nao robot=""
while [ $# -gt 0 ]; do
  case "$1" in
    --stage) stage="${2:?--stage needs a folder}"; stage_only=1; shift 2 ;;
    --dry-run) dry_run=1; shift ;;
    --no-build) build=0; shift ;;
    --location) location="${2:?--location needs a name}"; shift 2 ;;
    --robot) robot="${2:?--robot needs a name}"; shift 2 ;;
    --scenario) scenario="${2:?--scenario needs a name}"; shift 2 ;;
    --user) user="${2:?--user needs a name}"; shift 2 ;;
    -h|--help) usage ;;
    -*) echo "deploy: unknown option $1" >&2; usage ;;
    *) [ -z "$address" ] || { echo "deploy: two addresses: $address and $1" >&2; exit 2; }; address="$1"; shift ;;
  esac
done
[ -n "$robot" ] || { [ "$version" = v6 ] && robot=V6 || robot=Default; }
if [ "$stage_only" = 0 ] && [ -z "$address" ] && [ "$dry_run" = 0 ]; then
  echo "deploy: give the robot's ADDRESS, or --stage DIR, or --dry-run" >&2
  exit 2
fi
config="$TESSERA_ROOT/Config"
for kind in Robots:"$robot" Locations:"$location" Scenarios:"$scenario"; do
  folder="$config/${kind%%:*}/${kind#*:}"
  [ -d "$folder" ] || { echo "deploy: $folder does not exist" >&2; exit 1; }
done

# 1. Build.
bin="$TESSERA_ROOT/Build/nao-$version/bin"
if [ "$build" = 1 ]; then
  "$TESSERA_ROOT/Make/build-nao.sh" "$version" --target tessera replay
fi
# The ELF class byte tells a 32-bit (v4) from a 64-bit (v6) binary.
want_class=$([ "$version" = v4 ] && echo 1 || echo 2)
for program in tessera replay; do
  [ -x "$bin/$program" ] || { echo "deploy: $bin/$program is missing (build it, or drop --no-build)" >&2; exit 1; }
  class="$(od -An -tu1 -j4 -N1 "$bin/$program" | tr -d ' ')"
  [ "$class" = "$want_class" ] || { echo "deploy: $bin/$program is not a $version binary (ELF class $class)" >&2; exit 1; }
done

# 2. Stage.
[ -n "$stage" ] || stage="$TESSERA_ROOT/Build/deploy-$version"
# Only a folder this script staged before (it leaves a marker) or an empty one is replaced.
if [ -e "$stage" ] && [ ! -f "$stage/.tessera-stage" ] && [ -n "$(ls -A "$stage" 2>/dev/null)" ]; then
  echo "deploy: $stage exists and is not a stage of deploy.sh; not replacing it" >&2
  exit 1
fi
rm -rf "$stage"
mkdir -p "$stage/bin"
touch "$stage/.tessera-stage"
cp -p "$bin/tessera" "$bin/replay" "$stage/bin/"
rsync -a --exclude 'Locations/*/backgroundModel.json' "$config/" "$stage/Config/"
model="Locations/$location/backgroundModel.json"
if [ -f "$config/$model" ]; then
  cp -p "$config/$model" "$stage/Config/$model" # its time decides against the robot's copy
  model_note="with the background model of $location"
else
  model_note="no background model learned at $location yet"
fi
cat > "$stage/Config/settings.json" <<EOF
// Written by Make/deploy.sh: the robot, location and scenario this robot runs with.
{
  "robot": "$robot",
  "location": "$location",
  "scenario": "$scenario"
}
EOF
if [ "$version" = v6 ]; then
  mkdir -p "$stage/.config/systemd/user"
  cp "$TESSERA_ROOT/Util/Nao/tessera.service" "$stage/.config/systemd/user/"
fi
echo "deploy: staged $version in $stage (robot $robot, location $location, scenario $scenario; $model_note)"

# 3. Copy.
target="$user@$address"
ssh_options=(-o ConnectTimeout=5)
sync() { # sync FROM TO [rsync options]: one part of the stage to the robot
  local from="$1" to="$2"
  shift 2
  echo "  $to"
  rsync -rlptz --itemize-changes "$@" -e "ssh ${ssh_options[*]}" "$from" "$target:$to"
}
copy_all() { # copy_all [rsync options]
  sync "$stage/bin/" bin/ --delete "$@"
  # Models are left alone here: no deletion of a model the robot learned, no overwrite below.
  sync "$stage/Config/" Config/ --delete --filter='P Locations/*/backgroundModel.json' \
    --exclude='Locations/*/backgroundModel.json' "$@"
  if [ -f "$stage/Config/$model" ]; then # --update: a newer model on the robot stays
    sync "$stage/Config/" Config/ --update --include='Locations/' --include="Locations/$location/" \
      --include="$model" --exclude='*' "$@"
  fi
  if [ "$version" = v6 ]; then
    sync "$stage/.config/" .config/ "$@"
  fi
}

if [ "$dry_run" = 1 ]; then
  echo "deploy: would copy to ${address:+$target:}~ (sizes in bytes):"
  (cd "$stage" && find . -type f ! -name .tessera-stage -printf '  %P  %s\n' | sort)
  if [ -z "$address" ]; then
    echo "deploy: dry run without an address: nothing compared with a robot"
  elif ssh "${ssh_options[@]}" -o BatchMode=yes "$target" true 2>/dev/null; then
    echo "deploy: what differs on $target (rsync --dry-run):"
    copy_all --dry-run
  else
    echo "deploy: $target is not reachable over ssh: nothing compared with the robot"
  fi
  exit 0
fi
if [ "$stage_only" = 1 ]; then
  exit 0
fi

ssh "${ssh_options[@]}" "$target" 'mkdir -p bin Config .config/systemd/user'
copy_all
echo "deploy: copied to $target"
if [ "$version" = v6 ]; then
  ssh "${ssh_options[@]}" "$target" \
    'systemctl --user daemon-reload && systemctl --user enable tessera.service &&
     systemctl --user restart tessera.service && sleep 1 && systemctl --user --no-pager --lines=5 status tessera.service'
  echo "deploy: tessera.service restarted on $target (journalctl --user -u tessera -f there for its output)"
else
  echo "deploy: a NAO V4/V5 has no LoLA and no systemd user session; start it there with:"
  echo "  ssh $target 'nohup bin/tessera --no-lola > tessera.out 2>&1 &'   (NAOqi must not hold the cameras)"
fi
