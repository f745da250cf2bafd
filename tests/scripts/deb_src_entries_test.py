#!/usr/bin/env python3
"""scripts/deb-src-entries against sample apt configurations in temporary directories: the
classic one-line format and deb822, with and without deb-src entries of their own, commented and
disabled entries, options in brackets, third-party and cdrom entries, and none at all. Each
result is also given to apt itself (in a private directory, no network) to check that apt reads
it and sees the same deb-src entries. The machine's own apt configuration is never touched."""
import os
import shutil
import subprocess
import sys
import tempfile
import textwrap
import unittest

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts",
                      "deb-src-entries")
KEYRING = "/usr/share/keyrings/debian-archive-keyring.gpg"


def run_script(apt_etc, codename="trixie"):
    return subprocess.run([sys.executable, SCRIPT, "--apt-etc", apt_etc, "--codename", codename],
                          capture_output=True, text=True)


def stanzas(text):
    """The stanzas of a deb822 text as dicts (comments dropped)."""
    result = []
    for block in text.strip().split("\n\n"):
        fields = {}
        for line in block.splitlines():
            if line.startswith("#"):
                continue
            key, _, value = line.partition(":")
            fields[key] = value.strip()
        if fields:
            result.append(fields)
    return result


def apt_sees(sources_text, work):
    """The (type, uri, suite, component) source entries apt reads from sources_text."""
    parts = os.path.join(work, "parts")
    os.makedirs(parts, exist_ok=True)
    os.makedirs(os.path.join(work, "lists", "partial"), exist_ok=True)
    with open(os.path.join(parts, "out.sources"), "w") as f:
        f.write(sources_text)
    empty = os.path.join(work, "empty.list")
    open(empty, "w").close()
    # indextargets lists the index files an update would fetch, from the parsed entries alone
    out = subprocess.run(["apt-get", "-o", f"Dir::Etc::SourceList={empty}",
                          "-o", f"Dir::Etc::SourceParts={parts}",
                          "-o", f"Dir::State::Lists={os.path.join(work, 'lists')}",
                          "indextargets", "--no-release-info"],
                         capture_output=True, text=True)
    if out.returncode != 0 or out.stderr.strip():
        raise AssertionError("apt refused the entries:\n" + out.stderr + "\n" + sources_text)
    seen = set()
    for line in out.stdout.splitlines():
        if line.startswith("Description: "):
            uri, suite_component, kind = line[len("Description: "):].split()
            suite, _, component = suite_component.rpartition("/")
            seen.add((kind, uri.rstrip("/"), suite, component))
    return sorted(seen)


class DebSrcEntriesTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="deb_src_entries_test.")
        self.etc = os.path.join(self.dir, "etc-apt")
        os.makedirs(os.path.join(self.etc, "sources.list.d"))

    def tearDown(self):
        shutil.rmtree(self.dir)

    def write(self, name, text):
        with open(os.path.join(self.etc, name), "w") as f:
            f.write(textwrap.dedent(text))

    def check(self, codename="trixie"):
        out = run_script(self.etc, codename)
        self.assertEqual(out.returncode, 0, out.stderr)
        return out.stdout, stanzas(out.stdout)

    def test_classic_sources_list_without_deb_src(self):
        # a Debian 12 installed from the netinst image: one-line entries, deb-src commented out
        self.write("sources.list", """\
            deb http://deb.debian.org/debian/ bookworm main non-free-firmware
            # deb-src http://deb.debian.org/debian/ bookworm main non-free-firmware

            deb http://security.debian.org/debian-security bookworm-security main
            deb http://deb.debian.org/debian/ bookworm-updates main
            """)
        text, got = self.check("bookworm")
        self.assertEqual([(s["URIs"], s["Suites"], s["Components"]) for s in got], [
            ("http://deb.debian.org/debian/", "bookworm", "main non-free-firmware"),
            ("http://security.debian.org/debian-security", "bookworm-security", "main"),
            ("http://deb.debian.org/debian/", "bookworm-updates", "main")])
        self.assertTrue(all(s["Types"] == "deb-src" for s in got))
        self.assertIn(("Sources", "http://deb.debian.org/debian", "bookworm", "main"),
                      apt_sees(text, self.dir))

    def test_deb822_sources_as_docker_images_have_them(self):
        self.write("sources.list.d/debian.sources", f"""\
            Types: deb
            # http://snapshot.debian.org/archive/debian/20250520T000000Z
            URIs: http://deb.debian.org/debian
            Suites: trixie trixie-updates
            Components: main
            Signed-By: {KEYRING}

            Types: deb
            URIs: http://deb.debian.org/debian-security
            Suites: trixie-security
            Components: main
            Signed-By: {KEYRING}
            """)
        text, got = self.check()
        self.assertEqual(len(got), 2)
        self.assertEqual(got[0]["Suites"], "trixie trixie-updates")
        self.assertEqual(got[0]["Signed-By"], KEYRING)
        seen = apt_sees(text, self.dir)
        for suite in ("trixie", "trixie-updates"):
            self.assertIn(("Sources", "http://deb.debian.org/debian", suite, "main"), seen)
        self.assertIn(("Sources", "http://deb.debian.org/debian-security", "trixie-security",
                       "main"), seen)

    def test_both_formats_and_existing_deb_src_entries(self):
        self.write("sources.list", "deb-src http://deb.debian.org/debian trixie main\n")
        self.write("sources.list.d/debian.sources", """\
            Types: deb deb-src
            URIs: http://ftp.ca.debian.org/debian
            Suites: trixie
            Components: main contrib
            """)
        self.write("sources.list.d/backports.list",
                   "deb http://deb.debian.org/debian trixie-backports main\n")
        _, got = self.check()
        # the deb-src-only line has no deb to mirror; the others are mirrored once each
        self.assertEqual(sorted((s["URIs"], s["Suites"]) for s in got), [
            ("http://deb.debian.org/debian", "trixie-backports"),
            ("http://ftp.ca.debian.org/debian", "trixie")])

    def test_options_in_brackets_keep_the_keyring(self):
        self.write("sources.list", f"deb [ arch=amd64,i386 signed-by={KEYRING} ] "
                   "http://deb.debian.org/debian trixie main # the main archive\n")
        text, got = self.check()
        self.assertEqual(got, [{"Types": "deb-src", "URIs": "http://deb.debian.org/debian",
                                "Suites": "trixie", "Components": "main",
                                "Signed-By": KEYRING}])
        self.assertEqual(apt_sees(text, self.dir),
                         [("Sources", "http://deb.debian.org/debian", "trixie", "main")])

    def test_third_party_disabled_cdrom_and_other_releases_are_not_mirrored(self):
        self.write("sources.list", """\
            deb cdrom:[Debian GNU/Linux 13.0.0 _Trixie_ - Official amd64 DVD]/ trixie main
            deb https://deb.nodesource.com/node_20.x nodistro main
            deb http://deb.debian.org/debian bookworm main
            #deb http://deb.debian.org/debian trixie main
            deb http://deb.debian.org/debian stable main
            """)
        self.write("sources.list.d/off.sources", """\
            Types: deb
            URIs: http://deb.debian.org/debian
            Suites: trixie
            Components: non-free
            Enabled: no
            """)
        _, got = self.check()
        self.assertEqual([(s["URIs"], s["Suites"]) for s in got],
                         [("http://deb.debian.org/debian", "stable")])

    def test_no_debian_entry_is_a_clear_error(self):
        self.write("sources.list", "deb https://deb.nodesource.com/node_20.x nodistro main\n")
        out = run_script(self.etc)
        self.assertEqual(out.returncode, 2)
        self.assertEqual(out.stdout, "")
        self.assertIn("found no enabled Debian 'deb' entry for trixie", out.stderr)
        self.assertIn(os.path.join(self.etc, "sources.list"), out.stderr)
        self.assertIn("deb http://deb.debian.org/debian trixie main", out.stderr)

    def test_an_empty_configuration_is_a_clear_error(self):
        out = run_script(self.etc)
        self.assertEqual(out.returncode, 2)
        self.assertIn("nothing under " + self.etc, out.stderr)


if __name__ == "__main__":
    unittest.main(verbosity=2)
