openapi: 3.1.0
info:
  title: Swatch API
  version: 0.1.0
  summary: Capture procedural materials from flash photos; render their maps at any size.
  description: |
    A capture fits the semi-procedural material prior to one flash photo. It is queued and run
    by a worker; the result is a small material blob (prior weights plus pattern seeds) from
    which maps and renders are synthesised on request at any size up to 8192.

    Every `/v1` route needs `Authorization: Bearer swk_…`. Captures and materials belong to
    the key's tenant; another tenant's ids answer 404. Errors are RFC 9457
    `application/problem+json`. Any request but the event stream is answered within 30 s
    (else 503).

    **Signed URLs.** Where a client cannot send the header (`<img src>`, a texture loader,
    `EventSource`, a download link), every `GET` route also takes a signed URL: the path plus
    `expires` (Unix seconds), `tenant` and `signature` (HMAC-SHA256 under the server's key of
    the path, the expiry and the tenant). Capture and material responses carry them under
    `signed` (15 minutes by default). The signature covers the path only, so other query
    parameters (`size`, `format`, `preset`...) may be added; a changed path, expiry or tenant,
    an expired URL, or another server's key answers 401.
  license:
    name: MIT OR Apache-2.0
    identifier: MIT OR Apache-2.0
servers:
  - url: http://127.0.0.1:8080
security:
  - bearer: []
tags:
  - name: captures
  - name: materials
  - name: patterns
  - name: operations

paths:
  /v1/captures:
    post:
      tags: [captures]
      operationId: submitCapture
      summary: Submit a flash photo for capture.
      description: |
        The photo is decoded under the limits (20 MB, 8192 pixels a side) before anything is
        queued. With an `Idempotency-Key`, repeating the same request returns the same capture
        (with `Idempotent-Replayed: true`); the same key with a different request is 422.
      parameters:
        - $ref: '#/components/parameters/IdempotencyKey'
      requestBody:
        required: true
        content:
          multipart/form-data:
            schema:
              type: object
              required: [photo]
              properties:
                photo:
                  type: string
                  format: binary
                  description: A JPEG or PNG flash photo (at most 20 MB, 8192 pixels a side).
                options:
                  $ref: '#/components/schemas/CaptureOptions'
                pattern_image:
                  type: array
                  maxItems: 16
                  description: Grayscale images the patterns refer to as `image` by SHA-256.
                  items:
                    type: string
                    format: binary
            encoding:
              options:
                contentType: application/json
              photo:
                contentType: image/jpeg, image/png
              pattern_image:
                contentType: image/png, image/jpeg
      responses:
        '202':
          description: Accepted and queued (or, for a replay, the original capture).
          headers:
            Location:
              description: The capture's URL.
              schema:
                type: string
            Idempotent-Replayed:
              description: '`true` when this answers a repeated idempotent request.'
              schema:
                type: string
                enum: ['true']
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Accepted'
          links:
            GetCapture:
              operationId: getCapture
              parameters:
                id: '$response.body#/id'
            FollowCapture:
              operationId: captureEvents
              parameters:
                id: '$response.body#/id'
            CancelCapture:
              operationId: cancelCapture
              parameters:
                id: '$response.body#/id'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '413':
          $ref: '#/components/responses/TooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/Unprocessable'
        '429':
          $ref: '#/components/responses/TooManyRequests'
        '500':
          $ref: '#/components/responses/InternalError'
        '503':
          $ref: '#/components/responses/Unavailable'

  /v1/captures/{id}:
    parameters:
      - $ref: '#/components/parameters/CaptureId'
    get:
      tags: [captures]
      operationId: getCapture
      summary: A capture's (or an edit's) state, progress, result and error.
      security:
        - bearer: []
        - signed: []
      responses:
        '200':
          description: The capture.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Capture'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '500':
          $ref: '#/components/responses/InternalError'
        '503':
          $ref: '#/components/responses/Unavailable'
    delete:
      tags: [captures]
      operationId: cancelCapture
      summary: Cancel a queued or running capture (or edit).
      description: Cancelling a cancelled capture is fine; a succeeded or failed one is 409.
      responses:
        '200':
          description: The capture, now cancelled.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Capture'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '409':
          $ref: '#/components/responses/Conflict'
        '500':
          $ref: '#/components/responses/InternalError'
        '503':
          $ref: '#/components/responses/Unavailable'

  /v1/captures/{id}/events:
    parameters:
      - $ref: '#/components/parameters/CaptureId'
    get:
      tags: [captures]
      operationId: captureEvents
      summary: Server-sent events with a capture's (or an edit's) progress.
      security:
        - bearer: []
        - signed: []
      description: |
        A `progress` event (a `Capture` as JSON) whenever the capture changes, then one `done`
        event in its terminal state, after which the stream ends. An `error` event (a
        `Problem`) ends the stream if the store fails. Not subject to the request timeout.
      responses:
        '200':
          description: The event stream.
          content:
            text/event-stream:
              schema:
                type: string
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '500':
          $ref: '#/components/responses/InternalError'
        '503':
          $ref: '#/components/responses/Unavailable'

  /v1/materials:
    post:
      tags: [materials]
      operationId: importMaterial
      summary: Import a material blob.
      description: |
        The blob is validated (format, checksum, architecture, weights, pattern parameters).
        User images it refers to must have been uploaded by this tenant before.
      requestBody:
        required: true
        content:
          application/octet-stream:
            schema:
              type: string
              format: binary
              maxLength: 65536
      responses:
        '201':
          description: Stored.
          headers:
            Location:
              description: The material's URL.
              schema:
                type: string
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Material'
          links:
            GetMaterial:
              operationId: getMaterial
              parameters:
                id: '$response.body#/id'
            GetMaterialBlob:
              operationId: getMaterialBlob
              parameters:
                id: '$response.body#/id'
            GetMaterialMap:
              operationId: getMaterialMap
              parameters:
                id: '$response.body#/id'
            GetMaterialRender:
              operationId: getMaterialRender
              parameters:
                id: '$response.body#/id'
            GetMaterialHistory:
              operationId: getMaterialHistory
              parameters:
                id: '$response.body#/id'
            GetMaterialChildren:
              operationId: getMaterialChildren
              parameters:
                id: '$response.body#/id'
            EditMaterial:
              operationId: submitEdit
              parameters:
                id: '$response.body#/id'
            ExportMaterial:
              operationId: exportMaterial
              parameters:
                id: '$response.body#/id'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '413':
          $ref: '#/components/responses/TooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/Unprocessable'
        '500':
          $ref: '#/components/responses/InternalError'
        '503':
          $ref: '#/components/responses/Unavailable'

  /v1/materials/{id}:
    parameters:
      - $ref: '#/components/parameters/MaterialId'
    get:
      tags: [materials]
      operationId: getMaterial
      summary: A material's metadata, blob size, patterns, loss, lineage and links.
      security:
        - bearer: []
        - signed: []
      responses:
        '200':
          description: The material.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Material'
          links:
            GetMaterialChildren:
              operationId: getMaterialChildren
              parameters:
                id: '$response.body#/id'
            EditMaterial:
              operationId: submitEdit
              parameters:
                id: '$response.body#/id'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '500':
          $ref: '#/components/responses/InternalError'
        '503':
          $ref: '#/components/responses/Unavailable'

  /v1/materials/{id}/blob:
    parameters:
      - $ref: '#/components/parameters/MaterialId'
    get:
      tags: [materials]
      operationId: getMaterialBlob
      summary: The material blob.
      security:
        - bearer: []
        - signed: []
      parameters:
        - $ref: '#/components/parameters/IfNoneMatch'
      responses:
        '200':
          description: The blob.
          headers:
            ETag:
              $ref: '#/components/headers/ETag'
            Cache-Control:
              $ref: '#/components/headers/CacheControl'
          content:
            application/octet-stream:
              schema:
                type: string
                format: binary
        '304':
          $ref: '#/components/responses/NotModified'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '500':
          $ref: '#/components/responses/InternalError'
        '503':
          $ref: '#/components/responses/Unavailable'

  /v1/materials/{id}/history:
    parameters:
      - $ref: '#/components/parameters/MaterialId'
    get:
      tags: [materials]
      operationId: getMaterialHistory
      summary: The loss history of the capture that made the material.
      security:
        - bearer: []
        - signed: []
      responses:
        '200':
          description: The history (empty for imported materials).
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/History'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '500':
          $ref: '#/components/responses/InternalError'
        '503':
          $ref: '#/components/responses/Unavailable'

  /v1/materials/{id}/children:
    parameters:
      - $ref: '#/components/parameters/MaterialId'
    get:
      tags: [materials]
      operationId: getMaterialChildren
      summary: The materials edited from this one, oldest first.
      security:
        - bearer: []
        - signed: []
      parameters:
        - name: limit
          in: query
          description: Most children listed.
          schema:
            type: integer
            minimum: 1
            maximum: 1000
            default: 100
      responses:
        '200':
          description: The children (empty when the material was never edited).
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Children'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '422':
          $ref: '#/components/responses/Unprocessable'
        '500':
          $ref: '#/components/responses/InternalError'
        '503':
          $ref: '#/components/responses/Unavailable'

  /v1/materials/{id}/edits:
    parameters:
      - $ref: '#/components/parameters/MaterialId'
    post:
      tags: [materials]
      operationId: submitEdit
      summary: Queue an edit of a material (pattern edits and/or guide maps, then a fine-tune).
      description: |
        Changes the material's inputs (`patterns`: each `N=KIND[:key=value,...]`, as the
        `edits` preview parameter of maps and renders takes them) and/or pulls maps toward
        guide images, then fine-tunes the material's own weights for `iterations` (50 by
        default) against its photo. At least one pattern edit or guide is needed (else 422).
        The result is a new material whose `parent` is this one; this one never changes. The
        job is queued like a capture and followed, streamed and cancelled under
        `/v1/captures/{id}` (its `kind` is `edit`).

        The body is JSON, or multipart when images come with it: the same JSON as the `options`
        part, a `photo`, and guides `guide_albedo`, `guide_roughness`, `guide_height` (each a
        JPEG or PNG decoded under the photo limits; any size, resampled). The loss is taken
        against the material's own photo; a material without one (imported) needs a `photo`
        part, else 409. An edit may name a user image (`image:sha256=…`) that the material uses
        or that this tenant uploaded with an earlier capture. With an `Idempotency-Key`,
        repeating the same request returns the same job; the same key with a different request
        is 422.
      parameters:
        - $ref: '#/components/parameters/IdempotencyKey'
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/EditOptions'
          multipart/form-data:
            schema:
              type: object
              properties:
                options:
                  $ref: '#/components/schemas/EditOptions'
                photo:
                  type: string
                  format: binary
                  description: The photo to fine-tune against (needed for imported materials); at most 20 MB, 8192 pixels a side.
                guide_albedo:
                  type: string
                  format: binary
                  description: An sRGB picture of the albedo wanted.
                guide_roughness:
                  type: string
                  format: binary
                  description: A gray picture of the roughness wanted (its luminance is used).
                guide_height:
                  type: string
                  format: binary
                  description: A gray picture of the height wanted (its luminance is used).
            encoding:
              options:
                contentType: application/json
              photo:
                contentType: image/jpeg, image/png
              guide_albedo:
                contentType: image/jpeg, image/png
              guide_roughness:
                contentType: image/jpeg, image/png
              guide_height:
                contentType: image/jpeg, image/png
      responses:
        '202':
          description: Accepted and queued (or, for a replay, the original job).
          headers:
            Location:
              description: The job's URL (under `/v1/captures`).
              schema:
                type: string
            Idempotent-Replayed:
              description: '`true` when this answers a repeated idempotent request.'
              schema:
                type: string
                enum: ['true']
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Accepted'
          links:
            GetEdit:
              operationId: getCapture
              parameters:
                id: '$response.body#/id'
            FollowEdit:
              operationId: captureEvents
              parameters:
                id: '$response.body#/id'
            CancelEdit:
              operationId: cancelCapture
              parameters:
                id: '$response.body#/id'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '409':
          description: The material has no photo (it was imported) and none was sent.
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '413':
          $ref: '#/components/responses/TooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/Unprocessable'
        '429':
          $ref: '#/components/responses/TooManyRequests'
        '500':
          $ref: '#/components/responses/InternalError'
        '503':
          $ref: '#/components/responses/Unavailable'

  /v1/materials/{id}/export:
    parameters:
      - $ref: '#/components/parameters/MaterialId'
    get:
      tags: [materials]
      operationId: exportMaterial
      summary: 'The material for a 3D tool: glTF, GLB, MaterialX or a zip of every map.'
      description: |
        `gltf`: a glTF 2.0 file with its textures embedded as data URIs; `glb`: the same as
        binary glTF; `mtlx`: a zip of a MaterialX document (`standard_surface`) and the textures
        it names; `zip`: every map (normal and height at 16 bits, height also as EXR), a JSON
        manifest, and glTF and MaterialX documents that use them. The material sits on a quad of
        side 8 tiled 2×2 (one tile is the capture's plane of side 4), recorded in the manifest
        and the glTF's `extras`.
      security:
        - bearer: []
        - signed: []
      parameters:
        - name: format
          in: query
          required: true
          description: The file format.
          schema:
            type: string
            enum: [gltf, glb, mtlx, zip]
        - name: size
          in: query
          description: Texture side in pixels.
          schema:
            type: integer
            minimum: 1
            maximum: 2048
            default: 1024
        - name: preset
          in: query
          description: |
            `gltf`: glTF, three.js, Blender, Unity (OpenGL normals); `unreal`: Unreal Engine
            (DirectX normals in the zip); `orm`: a packed texture with ambient occlusion (from
            height) in R, roughness in G and metallic 0 in B.
          schema:
            type: string
            enum: [gltf, unreal, orm]
            default: gltf
        - $ref: '#/components/parameters/IfNoneMatch'
      responses:
        '200':
          description: The export, as an attachment.
          headers:
            ETag:
              $ref: '#/components/headers/ETag'
            Cache-Control:
              $ref: '#/components/headers/CacheControl'
          content:
            model/gltf+json:
              schema:
                type: string
            model/gltf-binary:
              schema:
                type: string
                format: binary
            application/zip:
              schema:
                type: string
                format: binary
        '304':
          $ref: '#/components/responses/NotModified'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '409':
          $ref: '#/components/responses/Conflict'
        '422':
          $ref: '#/components/responses/Unprocessable'
        '500':
          $ref: '#/components/responses/InternalError'
        '503':
          $ref: '#/components/responses/Unavailable'

  /v1/materials/{id}/maps/{map}:
    parameters:
      - $ref: '#/components/parameters/MaterialId'
      - name: map
        in: path
        required: true
        description: Which map.
        schema:
          type: string
          enum: [albedo, height, roughness, normal]
    get:
      tags: [materials]
      operationId: getMaterialMap
      summary: One map of the material at any size.
      security:
        - bearer: []
        - signed: []
      description: |
        Sizes up to 2048 are rendered in the request; larger ones are queued and answer 202
        with `Retry-After` until ready. Results are cached and immutable.
      parameters:
        - $ref: '#/components/parameters/Edits'
        - $ref: '#/components/parameters/Size'
        - name: format
          in: query
          description: '`png` (8-bit; albedo sRGB), `png16` (16-bit) or `exr` (32-bit float; albedo linear).'
          schema:
            type: string
            enum: [png, png16, exr]
            default: png
        - name: normal
          in: query
          description: Normal-map convention, OpenGL (green up) or DirectX; only normal maps use it.
          schema:
            type: string
            enum: [gl, dx]
            default: gl
        - $ref: '#/components/parameters/IfNoneMatch'
      responses:
        '200':
          $ref: '#/components/responses/Image'
        '202':
          $ref: '#/components/responses/RenderQueued'
        '304':
          $ref: '#/components/responses/NotModified'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '409':
          $ref: '#/components/responses/Conflict'
        '422':
          $ref: '#/components/responses/Unprocessable'
        '429':
          $ref: '#/components/responses/TooManyRequests'
        '500':
          $ref: '#/components/responses/InternalError'
        '503':
          $ref: '#/components/responses/Unavailable'

  /v1/materials/{id}/render:
    parameters:
      - $ref: '#/components/parameters/MaterialId'
    get:
      tags: [materials]
      operationId: getMaterialRender
      summary: The material under the flash (as the photo was taken), as an 8-bit PNG.
      security:
        - bearer: []
        - signed: []
      parameters:
        - $ref: '#/components/parameters/Edits'
        - $ref: '#/components/parameters/Size'
        - $ref: '#/components/parameters/IfNoneMatch'
      responses:
        '200':
          description: The render.
          headers:
            ETag:
              $ref: '#/components/headers/ETag'
            Cache-Control:
              $ref: '#/components/headers/CacheControl'
          content:
            image/png:
              schema:
                type: string
                format: binary
        '202':
          $ref: '#/components/responses/RenderQueued'
        '304':
          $ref: '#/components/responses/NotModified'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '409':
          $ref: '#/components/responses/Conflict'
        '422':
          $ref: '#/components/responses/Unprocessable'
        '429':
          $ref: '#/components/responses/TooManyRequests'
        '500':
          $ref: '#/components/responses/InternalError'
        '503':
          $ref: '#/components/responses/Unavailable'

  /v1/patterns:
    get:
      tags: [patterns]
      operationId: listPatterns
      summary: The pattern catalogue with parameter schemas and per-class defaults.
      security:
        - bearer: []
        - signed: []
      responses:
        '200':
          description: The catalogue.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Catalogue'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '500':
          $ref: '#/components/responses/InternalError'
        '503':
          $ref: '#/components/responses/Unavailable'

  /v1/patterns/{kind}/preview:
    parameters:
      - name: kind
        in: path
        required: true
        description: A pattern kind of the catalogue.
        schema:
          type: string
    get:
      tags: [patterns]
      operationId: previewPattern
      summary: A grayscale PNG of a pattern kind at its default parameters.
      security:
        - bearer: []
        - signed: []
      parameters:
        - name: seed
          in: query
          schema:
            type: integer
            minimum: 0
            maximum: 18446744073709551615
            default: 0
        - name: size
          in: query
          schema:
            type: integer
            minimum: 1
            maximum: 1024
            default: 256
        - $ref: '#/components/parameters/IfNoneMatch'
      responses:
        '200':
          description: The preview.
          headers:
            ETag:
              $ref: '#/components/headers/ETag'
            Cache-Control:
              $ref: '#/components/headers/CacheControl'
          content:
            image/png:
              schema:
                type: string
                format: binary
        '304':
          $ref: '#/components/responses/NotModified'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '422':
          $ref: '#/components/responses/Unprocessable'
        '500':
          $ref: '#/components/responses/InternalError'
        '503':
          $ref: '#/components/responses/Unavailable'

  /healthz:
    get:
      tags: [operations]
      operationId: healthz
      summary: Liveness.
      security: []
      responses:
        '200':
          description: The process serves.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Status'
        '503':
          $ref: '#/components/responses/Unavailable'

  /readyz:
    get:
      tags: [operations]
      operationId: readyz
      summary: Readiness (the database answers).
      security: []
      responses:
        '200':
          description: Ready.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Status'
        '503':
          $ref: '#/components/responses/Unavailable'

  /metrics:
    get:
      tags: [operations]
      operationId: metrics
      summary: Prometheus metrics.
      description: |
        Queue depth, job durations, capture iterations per second, render latency and
        request counts, in the Prometheus text format.
      security: []
      responses:
        '200':
          description: The metrics.
          content:
            text/plain:
              schema:
                type: string
        '503':
          $ref: '#/components/responses/Unavailable'

components:
  securitySchemes:
    bearer:
      type: http
      scheme: bearer
      description: An API key `swk_` followed by 32 letters and digits (`swatch-server keys create`).
    signed:
      type: apiKey
      in: query
      name: signature
      description: |
        A signed URL (`expires`, `tenant` and `signature` query parameters) as found under
        `signed` in capture and material responses; GET and HEAD only.

  parameters:
    Edits:
      name: edits
      in: query
      description: |
        An instant preview of pattern edits, without fine-tuning: `;`-separated `N=KIND[:key=value,...]`
        (N from 1), e.g. `2=bricks:rows=8;1=fbm:seed=3`. A parameter change keeps the input's
        other parameters and seed; another kind starts from its defaults with the input's seed.
        Drawn in the request (up to 2048) and not cached on the server.
      schema:
        type: string
        maxLength: 16384
    CaptureId:
      name: id
      in: path
      required: true
      description: A capture id.
      schema:
        type: string
    MaterialId:
      name: id
      in: path
      required: true
      description: A material id.
      schema:
        type: string
    Size:
      name: size
      in: query
      description: Side in pixels; up to 2048 rendered in the request, larger ones queued.
      schema:
        type: integer
        minimum: 1
        maximum: 8192
        default: 1024
    IfNoneMatch:
      name: If-None-Match
      in: header
      description: ETags the client holds; a match answers 304.
      schema:
        type: string
    IdempotencyKey:
      name: Idempotency-Key
      in: header
      description: Makes retries safe; 1 to 255 visible ASCII characters.
      schema:
        type: string
        minLength: 1
        maxLength: 255

  headers:
    ETag:
      description: Strong ETag, the quoted hex SHA-256 of the bytes.
      schema:
        type: string
    CacheControl:
      description: '`public, max-age=31536000, immutable` (the blob is `private`).'
      schema:
        type: string
    RetryAfter:
      description: Seconds to wait before retrying.
      schema:
        type: integer
        minimum: 0

  responses:
    Image:
      description: The encoded map.
      headers:
        ETag:
          $ref: '#/components/headers/ETag'
        Cache-Control:
          $ref: '#/components/headers/CacheControl'
      content:
        image/png:
          schema:
            type: string
            format: binary
        image/x-exr:
          schema:
            type: string
            format: binary
    RenderQueued:
      description: Too large to render in the request; queued. Ask again after `Retry-After`.
      headers:
        Retry-After:
          $ref: '#/components/headers/RetryAfter'
      content:
        application/json:
          schema:
            $ref: '#/components/schemas/RenderQueued'
    NotModified:
      description: The client's copy (by `If-None-Match`) is current.
      headers:
        ETag:
          $ref: '#/components/headers/ETag'
        Cache-Control:
          $ref: '#/components/headers/CacheControl'
    BadRequest:
      description: Malformed request (multipart, query string, headers).
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
    Unauthorized:
      description: Missing, malformed, unknown or revoked API key.
      headers:
        WWW-Authenticate:
          description: A Bearer challenge.
          schema:
            type: string
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
    NotFound:
      description: No such resource for this tenant.
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
    Conflict:
      description: The resource is in a state that does not allow this.
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
    TooLarge:
      description: Over the upload limit.
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
    UnsupportedMediaType:
      description: Wrong Content-Type, or a file that is not a JPEG or PNG.
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
    Unprocessable:
      description: Well-formed but invalid (parameters out of range, undecodable image, bad blob).
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
    TooManyRequests:
      description: This tenant's queue limit is reached.
      headers:
        Retry-After:
          $ref: '#/components/headers/RetryAfter'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
    InternalError:
      description: An unexpected failure (logged).
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
    Unavailable:
      description: The queue is full, the database is unavailable, or the request timed out.
      headers:
        Retry-After:
          $ref: '#/components/headers/RetryAfter'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'

  schemas:
    Problem:
      type: object
      description: RFC 9457 problem details.
      required: [type, title, status, detail]
      properties:
        type:
          type: string
          format: uri-reference
          description: '`urn:swatch:problem:<slug>`, or `about:blank` for plain HTTP statuses.'
        title:
          type: string
        status:
          type: integer
          minimum: 400
          maximum: 599
        detail:
          type: string

    JobState:
      type: string
      enum: [queued, running, succeeded, failed, cancelled]

    MaterialClass:
      type: string
      enum: [wood, leather, stone, metal, tiles, fabric]

    Pattern:
      type: object
      description: |
        A procedural pattern `{kind, params, seed}` (missing parameters take their defaults,
        the seed defaults to the position in the list) or a user image `{kind: image, sha256}`.
      required: [kind]
      additionalProperties: false
      properties:
        kind:
          type: string
          description: A kind of the catalogue, or `image`.
        params:
          type: object
          additionalProperties:
            type: number
        seed:
          type: integer
          minimum: 0
          maximum: 18446744073709551615
        sha256:
          type: string
          pattern: '^[0-9a-fA-F]{64}$'

    DetailLaw:
      type: object
      description: >-
        How the photo's luminance power falls with frequency above R0's Nyquist: its power per
        Fourier coefficient relative to its variance inside R0's passband, averaged over
        half-octave bands of radius, log-linear between the bands' centres and continued past
        the last one by the slope of the last two.
      required: [at, levels]
      additionalProperties: false
      properties:
        at:
          type: integer
          minimum: 1
          description: Radius where the first band starts, in cycles across the tile (R0's Nyquist, R0 / 2).
        levels:
          type: array
          minItems: 1
          maxItems: 8
          items:
            type: number
            exclusiveMinimum: 0
            maximum: 1
          description: One relative level per half-octave band, from `at` up.

    ScheduleKind:
      type: string
      enum: [paper, plateau, pyramid]
      default: pyramid
      description: >-
        How a capture spreads its iterations. `pyramid` (the default): coarse to fine, a quarter of
        the iterations at R0/4 (at most 300), a quarter at R0/2 (at most 400; where those are valid
        resolutions), then a fifth at R0 (at short budgets up to 200, from what the coarse levels
        left), stopping earlier on a plateau (never before 200 iterations there), its material
        the mean of the last 10 iterates there; the weights and Adam's moments carry over
        between levels, and each finished level is published as a preview (`preview` of the
        capture). `paper`: every iteration at R0, as the paper does. `plateau`: the same, stopping
        once the smoothed loss fell by under 1% over 200 iterations (never before 400).

    Schedule:
      type: object
      required: [kind, levels]
      properties:
        kind:
          $ref: '#/components/schemas/ScheduleKind'
        levels:
          type: array
          description: The levels, coarsest first; the last is at R0.
          items:
            type: object
            required: [resolution, iterations, lr]
            properties:
              resolution:
                type: integer
              iterations:
                type: integer
                minimum: 0
              lr:
                type: number
                description: Adam's learning rate at this level.
        average_last:
          type: integer
          minimum: 1
          default: 1
          description: >-
            The material's weights are the mean of the last level's last this many iterates
            (1: the last iterate, as the paper takes it; 10 for `pyramid`). Materials made before
            it was recorded read 1.
        stop:
          description: Early stopping on the last level; null when every iteration runs.
          oneOf:
            - type: 'null'
            - type: object
              required: [floor, half_life, window, min_gain]
              properties:
                floor:
                  type: integer
                half_life:
                  type: number
                window:
                  type: integer
                min_gain:
                  type: number

    RaceRecord:
      type: object
      required: [plan, winner, entries, losers_work]
      properties:
        plan:
          type: object
          required: [rounds]
          properties:
            rounds:
              type: array
              description: Iterations every surviving candidate ran in each round; the better half (rounded up) went on after each.
              items:
                type: integer
                minimum: 1
        winner:
          type: integer
          minimum: 0
          description: Index of the winner in `entries`.
        entries:
          type: array
          items:
            type: object
            required: [name, patterns, notes, scores]
            properties:
              name:
                type: string
                description: '`class`, `detail` or `structure:KIND`.'
              patterns:
                type: string
                description: The candidate's inputs in `--patterns` syntax.
              notes:
                type: array
                items:
                  type: string
                description: What was fitted to the photo.
              scores:
                type: array
                description: Mean loss over the last iterations of each round it ran (lower is better); null where not finite.
                items:
                  type: [number, 'null']
        losers_work:
          type: integer
          minimum: 0
          description: Iterations the losers ran; on one level taken off the winner's own (beyond the start choice's usual share), at a pyramid's coarse first level on top of them.

    CaptureOptions:
      type: object
      additionalProperties: false
      properties:
        class:
          $ref: '#/components/schemas/MaterialClass'
        patterns:
          description: >-
            How the inputs are chosen. `"auto"` (the default, also when null or absent)
            proposes candidate sets from the photo (the class defaults fitted to it, a detail set
            of spectrum-fitted noises and flakes, and up to two structures whose autocorrelation
            matches the photo's, such as bricks, hexagons, herringbone, planks, perforations or
            tread plate), races them with successive halving inside the iteration budget (the
            class defaults always reach the last round and keep the win unless beaten by 10%) and
            continues the winner (a coarse first level under 150 iterations, or a one-level
            capture under 500, takes the class defaults);
            `metadata.race` records the candidates, their scores and the winner. `"class"` takes
            the class defaults fitted to the photo (grain direction, brick courses and joints,
            the spectrum noise) without a race. Anything else is an explicit list, as pattern
            objects or in `--patterns` syntax.
          oneOf:
            - type: string
              maxLength: 16384
            - type: array
              minItems: 1
              maxItems: 16
              items:
                $ref: '#/components/schemas/Pattern'
            - type: 'null'
        schedule:
          $ref: '#/components/schemas/ScheduleKind'
        resolution:
          type: integer
          description: Optimisation resolution R0.
          minimum: 64
          maximum: 1024
          multipleOf: 32
          default: 256
        iterations:
          type: integer
          description: Adam iterations, the start choice's warm-up included; at most 10000 (the same bound for the CLI and the workers).
          minimum: 1
          maximum: 10000
          default: 2000
        seed:
          type: integer
          minimum: 0
          maximum: 18446744073709551615
          default: 0

    Accepted:
      type: object
      required: [id, url, state, signed]
      properties:
        id:
          type: string
          format: uuid
        url:
          type: string
        state:
          $ref: '#/components/schemas/JobState'
        signed:
          $ref: '#/components/schemas/SignedCaptureLinks'

    SignedCaptureLinks:
      type: object
      description: The capture's URLs, signed (usable without a key until `expires_at`).
      required: [expires_at, self, events]
      properties:
        expires_at:
          type: string
          format: date-time
        self:
          type: string
        events:
          type: string

    Capture:
      type: object
      description: A capture, or an edit of a material (both are jobs of the optimiser).
      required: [id, url, kind, state, iteration, total, loss, eta_seconds, attempts, result,
        preview, error, created_at, updated_at, finished_at, signed]
      properties:
        id:
          type: string
          format: uuid
        url:
          type: string
        kind:
          type: string
          enum: [capture, edit]
          description: '`capture` (from a photo) or `edit` (a fine-tune of a stored material, `POST /v1/materials/{id}/edits`).'
        state:
          $ref: '#/components/schemas/JobState'
        iteration:
          type: integer
          minimum: 0
        total:
          type: integer
          minimum: 0
        loss:
          type: [number, 'null']
        eta_seconds:
          type: [number, 'null']
        attempts:
          type: integer
          minimum: 0
        result:
          oneOf:
            - type: 'null'
            - type: object
              required: [material, url]
              properties:
                material:
                  type: string
                  format: uuid
                url:
                  type: string
        preview:
          description: >-
            The latest preview material while the capture runs: in a capture that chooses among
            starts (500 iterations or more), the first start's state 16 iterations in, a first
            material within seconds; then its state at the first progress report, every few
            hundred iterations after, and at the end of each level of a `pyramid` schedule (at
            that level's resolution). It is
            a material like any other (maps, renders, exports); null before the first and once
            the capture has ended (its previews stay readable, `preview_of` set).
          oneOf:
            - type: 'null'
            - type: object
              required: [material, url, level, resolution, iteration]
              properties:
                material:
                  type: string
                  format: uuid
                url:
                  type: string
                level:
                  type: integer
                  minimum: 0
                  description: The schedule level it comes from (0 is the coarsest).
                resolution:
                  type: integer
                  description: That level's optimisation resolution (the preview's own R0).
                iteration:
                  type: integer
                  minimum: 0
        error:
          type: [string, 'null']
        created_at:
          type: string
          format: date-time
        updated_at:
          type: string
          format: date-time
        finished_at:
          type: [string, 'null']
          format: date-time
        signed:
          $ref: '#/components/schemas/SignedCaptureLinks'

    Material:
      type: object
      required: [id, url, blob_bytes, resolution, architecture, height_scale, light_scale,
        specular, ior, patterns, pattern_spec, detail, loss, capture, parent, preview_of, edit, metadata, created_at,
        links, signed]
      properties:
        id:
          type: string
          format: uuid
        url:
          type: string
        blob_bytes:
          type: integer
          minimum: 1
        resolution:
          type: integer
        architecture:
          type: object
          required: [inputs, channels, kernel]
          properties:
            inputs:
              type: integer
            channels:
              type: integer
            kernel:
              type: integer
        height_scale:
          type: number
        light_scale:
          type: number
        specular:
          type: number
          minimum: 0.02
          maximum: 0.8
          description: >-
            Specular level F0, the reflectance at normal incidence: fitted with the rest of the
            material by captures of fewer than 500 iterations, kept from the parent by edits, and
            0.04 (a common dielectric's) otherwise.
        ior:
          type: number
          minimum: 1
          description: >-
            The index of refraction whose reflectance is `specular`: (1 + sqrt(F0)) / (1 - sqrt(F0)),
            as glTF's KHR_materials_ior and MaterialX's specular_IOR take it.
        patterns:
          type: array
          items:
            $ref: '#/components/schemas/Pattern'
        pattern_spec:
          type: string
        detail:
          description: >-
            The photo's detail law above the optimised resolution, measured at capture time
            from the photo at its own resolution and stored in the blob: maps rendered above
            `resolution` get as much fine detail as the photo had. Null where the photo was no
            larger than `resolution` (and for imports of blobs without one); such maps continue
            their own spectrum.
          oneOf:
            - type: 'null'
            - $ref: '#/components/schemas/DetailLaw'
        loss:
          type: [number, 'null']
          description: >-
            The training loss of the material's own weights (for a capture or edit, its
            final weights, evaluated once more at the end: the mean of the last iterates
            where its schedule averages them; for a preview, the iterate's when it was
            published); null for imports.
        capture:
          type: [string, 'null']
          description: The capture or edit job that made it; null for imports and previews.
        preview_of:
          type: [string, 'null']
          description: The capture this is a preview of (published while it ran); null for results and imports.
        parent:
          type: [string, 'null']
          description: The material it was edited from; null for captures and imports (and once that one is deleted).
        edit:
          description: The edit that made it; null for captures and imports.
          oneOf:
            - type: 'null'
            - $ref: '#/components/schemas/EditRecord'
        metadata:
          type: object
          description: What was recorded with it (class, options...); the loss history is at `links.history`, the edit under `edit`.
          properties:
            patterns_choice:
              type: string
              enum: [auto, class, explicit]
              description: How the capture chose its inputs (absent for imports).
            race:
              description: The race among candidate input sets of an `auto` capture; null or absent without one.
              oneOf:
                - type: 'null'
                - $ref: '#/components/schemas/RaceRecord'
            schedule:
              description: The levels the capture climbed through (absent for imports and older captures).
              $ref: '#/components/schemas/Schedule'
            tap_balance:
              type: number
              minimum: 0
              maximum: 1
              description: How far the photo term's VGG taps were weighted from the paper's texture distance (0) towards every tap counting alike (1); absent for imports and older captures, which used 0.
            spectrum_weight:
              type: number
              minimum: 0
              description: Weight of the photo term's spectrum part (the render's radial log power spectrum against the photo's, for grain and highlight speckle); 0 or absent (imports, older captures) when it was off.
            stop:
              description: Why the optimisation ended; null when it was stopped from outside.
              oneOf:
                - type: 'null'
                - type: object
                  required: [reason, iteration]
                  properties:
                    reason:
                      type: string
                      enum: [budget, plateau]
                    iteration:
                      type: integer
                    gain:
                      type: number
                      description: The smoothed loss's relative fall over the last window (plateau only).
        created_at:
          type: string
          format: date-time
        links:
          $ref: '#/components/schemas/MaterialLinks'
        signed:
          description: The same links signed (usable without a key until `expires_at`).
          allOf:
            - $ref: '#/components/schemas/MaterialLinks'
            - type: object
              required: [expires_at]
              properties:
                expires_at:
                  type: string
                  format: date-time

    MaterialLinks:
      type: object
      required: [self, blob, render, history, children, maps, exports]
      properties:
        self:
          type: string
        blob:
          type: string
        render:
          type: string
        history:
          type: string
        children:
          type: string
          description: The materials edited from it.
        edits:
          type: string
          description: Where edits of it are submitted (POST; not among the signed links).
        parent:
          type: string
          description: The material it was edited from, if any.
        capture:
          type: string
        maps:
          type: object
          required: [albedo, height, roughness, normal]
          additionalProperties:
            type: string
        exports:
          type: object
          required: [gltf, glb, mtlx, zip]
          additionalProperties:
            type: string

    EditOptions:
      type: object
      additionalProperties: false
      properties:
        patterns:
          description: Pattern edits, each `N=KIND[:key=value,...]` with N from 1 (e.g. `2=bricks:rows=8`); each input at most once.
          oneOf:
            - type: array
              maxItems: 16
              items:
                type: string
                maxLength: 1024
            - type: 'null'
        iterations:
          type: integer
          description: Adam iterations of the fine-tune.
          minimum: 1
          maximum: 10000
          default: 50

    EditRecord:
      type: object
      description: An edit as the worker recorded it with its result.
      properties:
        parent:
          type: string
          description: The material edited.
        patterns:
          type: array
          description: The pattern edits, `N=KIND[:key=value,...]`.
          items:
            type: string
        guides:
          type: array
          description: The guided maps.
          items:
            type: string
            enum: [albedo, roughness, height]
        iterations:
          type: integer
        loss:
          type: number
          description: The fine-tune's final loss.
        parent_loss:
          type: [number, 'null']
          description: The parent's final loss, for comparison.

    Children:
      type: object
      required: [material, children]
      properties:
        material:
          type: string
          description: The parent's URL.
        children:
          type: array
          description: The materials edited from it, oldest first.
          items:
            $ref: '#/components/schemas/Material'

    History:
      type: object
      required: [material, points]
      properties:
        material:
          type: string
        points:
          type: array
          description: >-
            The iterates' loss records, oldest first (at most 200, evenly spread, the last
            kept), each taken before its update. The final weights' own loss is the
            Material's `loss`, which none of these points is.
          items:
            type: object

    RenderQueued:
      type: object
      required: [state, job, retry_after]
      properties:
        state:
          type: string
          const: queued
        job:
          type: string
          format: uuid
        retry_after:
          type: integer
          minimum: 0

    ParamDef:
      type: object
      required: [name, doc, default, min, max, integer]
      properties:
        name:
          type: string
        doc:
          type: string
        default:
          type: number
        min:
          type: number
        max:
          type: number
        integer:
          type: boolean

    Catalogue:
      type: object
      required: [kinds, classes]
      properties:
        kinds:
          type: array
          items:
            type: object
            required: [name, description, role, code, params]
            properties:
              name:
                type: string
              description:
                type: string
              role:
                type: string
                enum: [noise, pattern]
              code:
                type: integer
              params:
                type: array
                items:
                  $ref: '#/components/schemas/ParamDef'
        classes:
          type: array
          items:
            type: object
            required: [class, patterns, pattern_spec]
            properties:
              class:
                $ref: '#/components/schemas/MaterialClass'
              patterns:
                type: array
                items:
                  $ref: '#/components/schemas/Pattern'
              pattern_spec:
                type: string

    Status:
      type: object
      required: [status]
      properties:
        status:
          type: string
