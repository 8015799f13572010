# Table of contents (Jupyter Book 1, sphinx-external-toc format).
# Only files listed here are built (only_build_toc_files: true in _config.yml).
format: jb-book
root: book/intro
parts:
  - numbered: true
    caption: Reading this book
    chapters:
      - file: book/01_how_to_use
  - numbered: true
    caption: From the slides
    chapters:
      - file: book/02_matrix_exponential
      - file: book/03_rotation_matrices
      - file: book/04_rodrigues
      - file: book/05_so3_exp_log
      - file: book/06_euler_angles
      - file: book/07_axis_angle
      - file: book/08_quaternions
      - file: book/15_calculus_so3
  - numbered: true
    caption: Verification and reference
    chapters:
      - file: book/09_verified_numerics
      - file: book/10_errata
      - file: book/11_api_reference
      - file: book/12_speed
      - file: book/14_rotation_object
  - numbered: true
    caption: Teaching
    chapters:
      - file: book/13_instructors
