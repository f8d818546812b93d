"""The library's errors as Python exceptions, with the CLI's file:line messages."""
import errno

import pytest

import vakhum


def test_malformed_input_is_a_parse_error_with_file_and_line(tmp_path):
    path = tmp_path / "hello.pgd"
    path.write_text("hello world\n")
    with pytest.raises(vakhum.ParseError) as caught:
        vakhum.read_pgd(path)
    assert isinstance(caught.value, ValueError)
    assert caught.value.file == str(path) and caught.value.line == 1
    assert str(caught.value).startswith(f"{path}:1: ")
    assert "expected" in str(caught.value)


def test_a_truncated_dof_block_names_its_line(tmp_path):
    text = vakhum.format_pgd(vakhum.example_trial()).splitlines(keepends=True)
    first_dof = next(i for i, line in enumerate(text) if line.startswith("!DOF"))
    path = tmp_path / "cut.pgd"
    path.write_text("".join(text[: first_dof + 3]))
    with pytest.raises(vakhum.ParseError, match=r"cut\.pgd:\d+: .*DOF"):
        vakhum.read_pgd(path)


def test_missing_files_are_file_not_found(tmp_path):
    with pytest.raises(FileNotFoundError) as caught:
        vakhum.read_pgd(tmp_path / "nosuch.pgd")
    assert caught.value.errno == errno.ENOENT
    assert str(tmp_path / "nosuch.pgd") in str(caught.value)


def test_unusable_input_is_an_input_error():
    with pytest.raises(vakhum.InputError, match="XYZ"):
        vakhum.example_trial().poses("XYZ")
    assert issubclass(vakhum.InputError, ValueError)


def test_an_output_in_a_missing_folder_is_refused(tmp_path):
    with pytest.raises(vakhum.OutputPathError, match="no such folder"):
        vakhum.write_pgd(vakhum.example_trial(), tmp_path / "nodir" / "x.pgd")
    assert not (tmp_path / "nodir").exists()
