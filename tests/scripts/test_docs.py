"""scripts/check_docs.py: the documentation's links and named paths resolve, and the checker
reports the ones that do not."""
import check_docs
from conftest import ROOT


def test_repository_docs_have_no_broken_references():
    broken = {path: check_docs.broken_references(ROOT, path) for path in check_docs.documents(ROOT)}
    assert {p: b for p, b in broken.items() if b} == {}


def test_checker_reports_broken_links_and_paths(tmp_path):
    (tmp_path / "docs" / "images").mkdir(parents=True)
    (tmp_path / "docs" / "images" / "a.png").write_bytes(b"")
    (tmp_path / "scripts").mkdir()
    (tmp_path / "scripts" / "tool").write_text("")
    (tmp_path / "README.md").write_text(
        "see [a](docs/images/a.png) and [b](docs/missing.md#part), `scripts/tool` and\n"
        "`scripts/gone.sh`, [web](https://example.org), `runs/anything`, `docs/X_*.md`\n"
        "```\nscripts/report runs/x --out `docs/made_by_the_command`\n```\n")
    assert check_docs.broken_references(str(tmp_path), str(tmp_path / "README.md")) == [
        (1, "link", "docs/missing.md"), (2, "path", "scripts/gone.sh")]
    assert check_docs.main(["check_docs", str(tmp_path)]) == 1
