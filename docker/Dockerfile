# zenoqi: one image for the router and the four services (docker/compose.yaml picks the command).
#
# BASE: python:3.11-slim as users pull it, or any Debian with CPython 3.11 (docker/build.sh
# makes one offline with debootstrap). A wheelhouse in docker/wheels (build.sh fills it) is
# installed with no index at all; without one, pip reaches the package index.
ARG BASE=python:3.11-slim
FROM ${BASE}

# OSMesa: MuJoCo renders pictures offscreen without a GPU or a display; libgomp: Pinocchio's
# OpenMP (the offline base has both)
RUN if ! ldconfig -p | grep -q libOSMesa || ! ldconfig -p | grep -q libgomp; then \
      apt-get update && apt-get install -y --no-install-recommends libosmesa6 libgl1 libgomp1 \
      && rm -rf /var/lib/apt/lists/*; \
    fi
ENV MUJOCO_GL=osmesa PYOPENGL_PLATFORM=osmesa PYTHONUNBUFFERED=1

# a virtual environment: Debian's own Python refuses system-wide pip installs (PEP 668)
RUN python3 -m venv /opt/venv
ENV PATH=/opt/venv/bin:$PATH

WORKDIR /opt/zenoqi
COPY pyproject.toml README.md ./
COPY shared_memory shared_memory
COPY robot_sim robot_sim
COPY services services
COPY lab lab
COPY configs configs
COPY zenoqi zenoqi
# editable: zenoqi/ links the folders above in as its subpackages (zenoqi.services, ...).
# The wheelhouse is mounted for this step only: it does not stay in the image.
RUN --mount=type=bind,source=docker/wheels,target=/wheels \
    if ls /wheels/*.whl >/dev/null 2>&1; then \
      pip install --no-cache-dir --no-index --find-links /wheels --upgrade setuptools wheel \
      && pip install --no-cache-dir --no-index --find-links /wheels --no-build-isolation -e . ; \
    else \
      pip install --no-cache-dir -e . ; \
    fi

# the stack's configs are mounted here by compose (configs/ of the checkout, read-only)
ENV ZENOQI_CONFIG_DIR=/etc/zenoqi
EXPOSE 7447
CMD ["python", "-m", "zenoqi.services.cli", "--help"]
