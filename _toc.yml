# Table of contents (Jupyter Book 1, sphinx-external-toc format).
# Only files listed here are built (only_build_toc_files: true in _config.yml).
# File names follow the reading order: NN_ is chapter NN, aN_ is appendix N.
format: jb-book
root: book/intro
parts:
  - numbered: false
    caption: Reading this book
    chapters:
      - file: book/00_how_to_use
  - numbered: true
    caption: Foundations
    chapters:
      - file: book/01_frames
      - file: book/02_matrix_exponential
      - file: book/03_rotation_matrices
      - file: book/04_rodrigues
      - file: book/05_so3_exp_log
  - numbered: true
    caption: Parameterisations
    chapters:
      - file: book/06_euler_angles
      - file: book/07_axis_angle
      - file: book/08_quaternions
  - numbered: true
    caption: Working with rotations
    chapters:
      - file: book/09_rotation_object
      - file: book/10_calculus_so3
      - file: book/11_rotation_averaging
      - file: book/12_rigid_motions
  - numbered: false
    caption: Appendices
    chapters:
      - file: book/a1_verified_numerics
      - file: book/a2_speed
      - file: book/a3_api_reference
      - file: book/a4_errata
      - file: book/a5_instructors
      - file: book/a6_grading
